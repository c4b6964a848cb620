#!/usr/bin/env bash
# Lists source files in src/ over 500 lines and functions over 80 lines (Universal Ctags' end: field,
# from a function's first to its last line); the generated glad loader is left out. Exit 1 if any.
#   scripts/check-function-length.sh [MAX_FILE_LINES] [MAX_FUNCTION_LINES]
set -euo pipefail
cd "$(dirname "$0")/.."
max_file=${1:-500}; max_fn=${2:-80}
status=0
while IFS= read -r f; do
  n=$(wc -l < "$f")
  if [ "$n" -gt "$max_file" ]; then echo "file $f: $n lines"; status=1; fi
done < <(find src python/src -path src/render/glad -prune -o \( -name '*.cpp' -o -name '*.h' \) -print | sort)
while IFS=$'\t' read -r name file line end; do
  len=$((end - line + 1))
  if [ "$len" -gt "$max_fn" ]; then echo "function $file:$line $name: $len lines"; status=1; fi
done < <(find src python/src -path src/render/glad -prune -o \( -name '*.cpp' -o -name '*.h' \) -print | sort |
         ctags --languages=C++ --kinds-C++=f --fields=+ne -x --_xformat='%N	%F	%n	%{end}' -L - 2>/dev/null |
         awk -F'\t' '$4 != ""')
exit "$status"
