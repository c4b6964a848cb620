#!/usr/bin/env bash
# Builds flythrough with AddressSanitizer + UndefinedBehaviorSanitizer (gcc, RelWithDebInfo) in
# build-asan and runs the CTest suite there; any sanitizer report fails its test. docs/robustness.md.
#
#   scripts/run-sanitizers.sh               # everything except the slow/golden labels below
#   scripts/run-sanitizers.sh -L pathfile   # extra arguments go to ctest
#   FLYTHROUGH_ASAN_EXCLUDE= scripts/run-sanitizers.sh   # exclude nothing
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
build=${FLYTHROUGH_ASAN_BUILD:-$repo/build-asan}
# Golden-image comparisons render many frames on llvmpipe, which ASan slows ~10x; they exercise the
# same code paths as the render tests that do run. Override to include them.
exclude=${FLYTHROUGH_ASAN_EXCLUDE-golden}

start=$(date +%s)
cmake -S "$repo" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFLYTHROUGH_SANITIZE=ON \
  -DFLYTHROUGH_BENCHMARKS=OFF >/dev/null
cmake --build "$build"
built=$(date +%s)

# Stop at the first report with a stack; leaks are findings too, except the GL stack's (lsan.supp).
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$repo/lsan.supp:print_suppressions=0

ctest_args=(--test-dir "$build" -j2 --output-on-failure --timeout 600)
[ -n "$exclude" ] && ctest_args+=(-LE "$exclude")
status=0
ctest "${ctest_args[@]}" "$@" || status=$?
end=$(date +%s)
echo "run-sanitizers: build $((built - start)) s, tests $((end - built)) s, total $((end - start)) s"
exit $status
