#!/usr/bin/env bash
# flythrough against pyrender on the same model and camera poses, round robin in one run, so that
# both see the same machine load (docs/performance.md, "Against pyrender"). Both render 1280x720
# with 4x MSAA over OSMesa llvmpipe.
#
#   scripts/bench-vs-pyrender.sh VENV_PYTHON MODEL.gltf [FRAMES] [REPEAT] [FLYTHROUGH]
#   scripts/bench-vs-pyrender.sh /work/venv-pyrender/bin/python ../shared/gltf-samples/Avocado/glTF/Avocado.gltf 30 3
#
# Rows, per repetition: flythrough's whole `render` command (start-up, scene loading, shader
# compilation, every frame drawn, read back and written as PNG) as wall and CPU ms per frame; then
# pyrender's per-frame mean from scripts/bench-pyrender.py (render + readback, loading and the first
# frame left out) without and with writing PNGs, and the wall and CPU ms per frame of its whole
# process. A second flythrough row renders `plain` (--environment none --shadows off: the lighting
# the issue's reference figures were taken with), so both lightings meet pyrender in one run. The
# 1-minute load average is printed before each row.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
python="${1:?usage: bench-vs-pyrender.sh VENV_PYTHON MODEL.gltf [FRAMES] [REPEAT] [FLYTHROUGH]}"
model="${2:?usage: bench-vs-pyrender.sh VENV_PYTHON MODEL.gltf [FRAMES] [REPEAT] [FLYTHROUGH]}"
frames="${3:-30}"
repeat="${4:-3}"
flythrough="${5:-$here/build/src/app/flythrough}"
[ -f "$model" ] || { echo "bench-vs-pyrender: $model: no such file" >&2; exit 2; }
model="$(realpath "$model")"  # pyrender runs in the work folder
case "$frames$repeat" in *[!0-9]*) echo "bench-vs-pyrender: FRAMES and REPEAT are positive integers" >&2; exit 2 ;; esac
work="$(mktemp -d "${TMPDIR:-/tmp}/bench-vs-pyrender.XXXXXX")"
trap 'rm -rf "$work"' EXIT

# Whole command: prints "WALL_S CPU_S" (user + system of all its threads).
timed() { /usr/bin/time -f "%e %U %S" -o "$work/time" "$@" >/dev/null 2>&1; awk '{print $1, $2 + $3}' "$work/time"; }
per_frame() { awk -v n="$2" '{printf "wall %6.1f ms/frame  CPU %6.1f ms/frame", 1000 * $1 / n, 1000 * $2 / n}' <<<"$1"; }

"$flythrough" render "$model" -o "$work/cams" --frames "0-$((frames - 1))" --quiet  # cameras.json for pyrender
for r in $(seq "$repeat"); do
  load() { cut -d' ' -f1 /proc/loadavg; }
  rm -rf "$work/out"
  echo "run $r  load $(load)  flythrough render (defaults, whole command, $frames PNGs): $(per_frame "$(timed "$flythrough" render "$model" -o "$work/out" --frames "0-$((frames - 1))" --quiet)" "$frames")"
  rm -rf "$work/out"
  echo "run $r  load $(load)  flythrough render (plain: --environment none --shadows off, whole command, $frames PNGs): $(per_frame "$(timed "$flythrough" render "$model" -o "$work/out" --frames "0-$((frames - 1))" --quiet --environment none --shadows off)" "$frames")"
  for png in no yes; do
    extra=(); [ "$png" = yes ] && extra=(--png "$work/py")
    line="$(cd "$work" && /usr/bin/time -f "%e %U %S" -o "$work/time" "$python" "$here/scripts/bench-pyrender.py" "$model" "$work/cams/cameras.json" --frames "$((frames - 1))" "${extra[@]}" 2>/dev/null)"
    echo "run $r  load $(load)  $line; whole process: $(per_frame "$(awk '{print $1, $2 + $3}' "$work/time")" "$frames")"
  done
done
