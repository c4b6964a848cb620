#!/usr/bin/env bash
# The installed binary works on its own: `cmake --install BUILD --prefix P` into a temporary prefix,
# then P/bin/flythrough renders one small frame from / with a bare environment, and its own `verify`
# calls the result complete.
#
#   bash tests/app/install_test.sh CMAKE_COMMAND BUILD_DIR   # CTest: install_renders_one_frame
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: $0 CMAKE_COMMAND BUILD_DIR" >&2; exit 2; }
cmake=$1
build=$2
prefix=$(mktemp -d /tmp/flythrough-install-test.XXXXXX)
trap 'rm -rf "$prefix"' EXIT
"$cmake" --install "$build" --prefix "$prefix" >/dev/null
ft=$prefix/bin/flythrough
[ -x "$ft" ] || { echo "install_test: FAIL: no $ft after cmake --install" >&2; exit 1; }
cd /
# A bare environment, but the sanitizer settings of a sanitizer build pass through (its leak
# suppressions for Mesa live in LSAN_OPTIONS).
bare=(env -i PATH=/usr/bin:/bin)
for name in ASAN_OPTIONS LSAN_OPTIONS UBSAN_OPTIONS; do
  [ -n "${!name:-}" ] && bare+=("$name=${!name}")
done
"${bare[@]}" "$ft" render -o "$prefix/out" --size 32x18 --frames 0 --samples 1 --quiet
"${bare[@]}" "$ft" verify "$prefix/out" >/dev/null
[ -s "$prefix/out/frame_00000.png" ] || { echo "install_test: FAIL: no frame rendered" >&2; exit 1; }
echo "install_test: PASS: $ft rendered and verified one frame"
