#!/usr/bin/env bash
# Refactoring check: renders the default fly-through and an orbit of every sample scene with two
# flythrough binaries and compares every frame and cameras.json byte for byte. Used for moves-and-
# splits changes that must not change a pixel (docs/architecture.md).
#
#   scripts/check-byte-identical.sh OLD_BINARY NEW_BINARY [SAMPLES_DIR]
#
# Default fly-through: all 901 frames at 320x180 and every 30th frame at 1280x720. Each scene under
# SAMPLES_DIR (default ../shared/gltf-samples; skipped when absent): 8 orbit frames at 320x180, every
# .gltf/.glb found. Exit 0 when everything matches, 1 naming the first difference.
set -euo pipefail
old=$(realpath "$1"); new=$(realpath "$2")
repo=$(cd "$(dirname "$0")/.." && pwd)
samples=${3:-$repo/../shared/gltf-samples}
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
export GALLIUM_OVERRIDE_CPU_CAPS=sse4.1
fail=0
run_both() {  # name, then render arguments (without -o)
  local name=$1; shift
  local rc_old=0 rc_new=0
  "$old" render "$@" -o "$work/old/$name" --quiet >"$work/old.log" 2>&1 || rc_old=$?
  "$new" render "$@" -o "$work/new/$name" --quiet >"$work/new.log" 2>&1 || rc_new=$?
  if [ "$rc_old" != "$rc_new" ]; then echo "DIFF $name: exit $rc_old vs $rc_new"; fail=1; return; fi
  if ! cmp -s "$work/old.log" "$work/new.log"; then echo "DIFF $name: messages differ"; diff "$work/old.log" "$work/new.log" | head -5; fail=1; fi
  if [ -d "$work/old/$name" ] && ! diff -rq "$work/old/$name" "$work/new/$name" >/dev/null 2>&1; then
    echo "DIFF $name: output differs"; diff -rq "$work/old/$name" "$work/new/$name" | head -5; fail=1; return
  fi
  echo "same $name ($(ls "$work/old/$name" 2>/dev/null | wc -l) files, exit $rc_old)"
  rm -rf "$work/old/$name" "$work/new/$name"
}
run_both default-small --size 320x180
run_both default-720p --frames 0-900:30
if [ -d "$samples" ]; then
  i=0
  while IFS= read -r -d '' scene; do
    i=$((i + 1))
    run_both "sample-$i" "$scene" --size 320x180 --frames 0-239:30
  done < <(find "$samples" \( -name '*.gltf' -o -name '*.glb' \) -print0 | sort -z)
fi
[ "$fail" = 0 ] && echo "check-byte-identical: all outputs identical" || echo "check-byte-identical: differences found"
exit "$fail"
