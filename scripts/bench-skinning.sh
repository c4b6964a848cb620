#!/usr/bin/env bash
# Skinning cost, whole-command: `flythrough render` of a 100k-vertex tube skinned to 64 joints
# (rest pose = bind pose, so the same pixels) against the same tube unskinned, at 1280x720,
# alternating the two REPEAT times in one run; prints each run's wall and CPU time (user + system,
# all threads: less disturbed by other load than wall time), the medians and their ratios. Scenes from scripts/make-skin-bench-scene.py into BUILD/bench-skin/. docs/performance.md
# ("Skinning") has the figures.
#
#   scripts/bench-skinning.sh [BUILD=build] [FRAMES=30] [REPEAT=3]
set -euo pipefail
build=${1:-build}
frames=${2:-30}
repeat=${3:-3}
exe="$build/src/app/flythrough"
dir="$build/bench-skin"
python3 "$(dirname "$0")/make-skin-bench-scene.py" "$dir"
declare -A times cpu
TIMEFORMAT='%R %U %S'
for ((i = 0; i < repeat; ++i)); do
  for kind in unskinned skinned; do
    rm -rf "$dir/out-$kind"
    read -r wall user sys < <({ time "$exe" render "$dir/$kind.gltf" -o "$dir/out-$kind" --size 1280x720 \
                                  --frames "0-$((frames - 1))" --quiet 2>/dev/null; } 2>&1)
    c=$(echo "$user + $sys" | bc -l)
    times[$kind]+="$wall "
    cpu[$kind]+="$c "
    printf '%-10s run %d: %.2f s wall, %.2f s CPU for %d frames\n' "$kind" "$i" "$wall" "$c" "$frames"
  done
done
median() { tr ' ' '\n' | grep -v '^$' | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
u=$(echo "${times[unskinned]}" | median)
s=$(echo "${times[skinned]}" | median)
cu=$(echo "${cpu[unskinned]}" | median)
cs=$(echo "${cpu[skinned]}" | median)
printf 'median wall: unskinned %.2f s, skinned %.2f s, skinned / unskinned = %.3f\n' "$u" "$s" "$(echo "$s / $u" | bc -l)"
printf 'median CPU:  unskinned %.2f s, skinned %.2f s, skinned / unskinned = %.3f (load average %s)\n' \
  "$cu" "$cs" "$(echo "$cs / $cu" | bc -l)" "$(cut -d' ' -f1-3 /proc/loadavg)"
