#!/usr/bin/env bash
# Builds flythrough with AddressSanitizer + UndefinedBehaviorSanitizer (gcc, RelWithDebInfo) in
# build-asan and runs the CTest suite there; any sanitizer report fails its test. docs/robustness.md.
#
#   scripts/run-sanitizers.sh               # everything except the golden label
#   scripts/run-sanitizers.sh -L pathfile   # extra arguments go to every ctest pass
#   FLYTHROUGH_ASAN_EXCLUDE= scripts/run-sanitizers.sh   # exclude no label
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
build=${FLYTHROUGH_ASAN_BUILD:-$repo/build-asan}
# Golden-image comparisons render many frames on llvmpipe, which ASan slows several times; they
# run the same render code as the render tests that do run here. The python label is not built here
# (CMakeLists.txt: no module with FLYTHROUGH_SANITIZE: an ASan extension needs libasan preloaded into
# python3) and is excluded so an old build folder's tests cannot run either.
exclude=${FLYTHROUGH_ASAN_EXCLUDE-golden|python}

start=$(date +%s)
# -O1 -g1 instead of RelWithDebInfo's -O2 -g: half the compile time (measured on tinygltf_impl.cpp,
# cli.cpp, convert.cpp) for the 2-core CI budget; -g1 keeps file:line in every sanitizer stack.
cmake -S "$repo" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFLYTHROUGH_SANITIZE=ON \
  -DFLYTHROUGH_BENCHMARKS=OFF "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" \
  "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" >/dev/null
cmake --build "$build"
built=$(date +%s)

# Stop at the first report with a stack; leaks are findings too, except the GL stack's (lsan.supp).
# intercept_tls_get_addr=0: GCC 12's runtime misreads some of Mesa's dynamic TLS blocks as glibc
# 2.19 headers and LSan's tracer then crashes ("Tracer caught signal 11") after a passing test;
# our code's TLS is static, so nothing of ours goes unscanned.
asan=detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1
asan+=:check_initialization_order=1:intercept_tls_get_addr=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$repo/lsan.supp:print_suppressions=0

# The viewer's X11 tests run without leak checking, set where they are registered
# (tests/viewer/CMakeLists.txt): GLFW unloads Mesa's GLX driver (swrast_dri.so) before LSan runs,
# so the driver's own allocations show as <unknown module> and no suppression can name them; ASan
# and UBSan still check them. The long-render memory test compares peak RSS, which ASan's
# freed-memory quarantine inflates by itself: it runs in its own pass without the quarantine.
no_quarantine='^LongRender\.'

common=(--test-dir "$build" -j2 --output-on-failure --timeout 600)
[ -n "$exclude" ] && common+=(-LE "$exclude")
status=0
ASAN_OPTIONS=$asan ctest "${common[@]}" -E "$no_quarantine" "$@" || status=1
ASAN_OPTIONS=$asan:quarantine_size_mb=0 ctest "${common[@]}" -R "$no_quarantine" "$@" || status=1
end=$(date +%s)
echo "run-sanitizers: build $((built - start)) s, tests $((end - built)) s, total $((end - start)) s"
exit $status
