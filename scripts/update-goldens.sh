#!/usr/bin/env bash
# Regenerates the golden images for review (tests/golden/README.md): rebuilds flythrough, regenerates
# the test scenes, rewrites the goldens with UPDATE_GOLDEN=1, runs the golden tests again against the
# new goldens (the sensitivity cases must still fail their deliberate changes), and lists what changed.
#
#   scripts/update-goldens.sh                 # build/, every golden case
#   scripts/update-goldens.sh BUILD 'hierarchy|samplers'   # another build folder, cases matching a regex
#
# It never commits: review the new PNGs (git diff --stat, an image viewer) and commit them yourself.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
regex=${2:-}

python3 "$root/scenes/test/make-test-scenes.py"
if [[ -f $build/CMakeCache.txt ]]; then
  cmake "$build" >/dev/null            # picks up new case folders
else
  cmake -S "$root" -B "$build" -G Ninja >/dev/null
fi
cmake --build "$build" --target flythrough

args=(--test-dir "$build" -L golden -j "$(nproc)" --output-on-failure)
if [[ -n $regex ]]; then
  args+=(-R "$regex")
fi
UPDATE_GOLDEN=1 ctest "${args[@]}"
ctest "${args[@]}"
echo "Changed (review before committing):"
git -C "$root" status --short -- tests/golden scenes/test
