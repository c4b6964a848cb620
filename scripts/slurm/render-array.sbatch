#!/usr/bin/env bash
# One chunk of a fly-through per Slurm array task.
#
# Usage:
#   sbatch --array=0-N-1 scripts/slurm/render-array.sbatch OUTDIR [SCENE] [PATH] [render options...]
#
# e.g. sbatch --array=0-31 scripts/slurm/render-array.sbatch /shared/out scene.glb path.json --size 3840x2160
# Task I of the array runs, on shared storage,
#   flythrough render [SCENE] [PATH] -o OUTDIR [render options...] \
#     --chunk $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT --skip-existing
# and writes that render's log (progress and the closing "N frames in T s (F fps)" line) to
# OUTDIR/logs/chunk-I.log (the previous attempt's log, if any, is kept as chunk-I.log.prev). Only a
# regular file there is replaced: a symbolic link, FIFO, device or folder at either name, or a link at
# OUTDIR/logs, is refused with exit 2 before flythrough runs, so no log is written outside OUTDIR.
# scripts/slurm/submit.sh submits this and the finishing job (verify, video) together.
#
# - flythrough is $FLYTHROUGH when set, else the first one on PATH (sbatch passes the caller's environment).
# - SCENE and PATH come before the first option, as with `flythrough render`.
# - OUTDIR is a folder of frames: a video name (.mp4 .mkv .mov .webm) is refused, since chunks write
#   frames and `flythrough encode` makes the video once all are there; -o, --chunk and --quiet in the
#   options are refused too (this script sets the first two, and the log needs the summary line).
# - Nothing is added beyond --chunk and --skip-existing: not --deterministic, not --threads.
# - CPUs: llvmpipe starts one rasterizer thread per core it sees, whatever Slurm allocated, so the task
#   sets LP_NUM_THREADS=$SLURM_CPUS_PER_TASK (unless already set). The default 2 CPUs fits the smallest
#   nodes; ask for more with `sbatch --cpus-per-task=C` (PNG encoder threads: add --threads C yourself).
# - A requeued task (--requeue: node failure, preemption, `scontrol requeue JOB_I`) resumes where it
#   stopped, because finished frames are kept (--skip-existing) and frames are written atomically.
#   To re-run chunk I as a new one-task job, keep the chunk count: FLYTHROUGH_CHUNKS=N sbatch --array=I ...
#   (SLURM_ARRAY_TASK_COUNT would be 1).
# - Requeue on failure: when flythrough fails at run time (exit 1) the task requeues itself, up to
#   FLYTHROUGH_MAX_REQUEUES times (default 2, counted by SLURM_RESTART_COUNT); bad input (exit 2: a bad
#   scene, path or option, an output in the way) and this script's own refusals (exit 2) are not retried.
#
# Exit status: flythrough's (0 done, 1 runtime failure, 2 bad input, 3 out of memory, 130/143 interrupted); 2 for bad usage.
#SBATCH --job-name=flythrough-render
#SBATCH --cpus-per-task=2
#SBATCH --ntasks=1
#SBATCH --requeue
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail

die() { echo "render-array: $*" >&2; exit 2; }

# Logs get the frames' rule (docs/farm.md, "Logs"): a log is a new regular file inside OUTDIR. A
# symbolic link (dangling or not), FIFO, device, socket or folder at its name, or a link at
# OUTDIR/logs, is refused (exit 2, never retried), and the log is opened once with noclobber, which
# creates it with O_EXCL: a link planted after the checks makes the open fail instead of being
# written through.
in_the_way() {  # NAME: what stands at NAME when it is not a regular file (nothing when it is, or is absent)
  if [ -L "$1" ]; then echo "a symbolic link"
  elif [ -d "$1" ]; then echo "a folder"
  elif [ -p "$1" ]; then echo "a FIFO"
  elif [ -b "$1" ] || [ -c "$1" ]; then echo "a device"
  elif [ -S "$1" ]; then echo "a socket"
  elif [ -e "$1" ] && [ ! -f "$1" ]; then echo "something other than a regular file"
  fi
}
check_log_name() {  # NAME
  local kind
  kind=$(in_the_way "$1")
  [ -z "$kind" ] || die "$1: $kind is in the way (only a regular file is replaced; remove it)"
}
log_folder() {  # OUTDIR: makes OUTDIR/logs, refusing a link there
  [ ! -L "$1/logs" ] || die "$1/logs: a symbolic link is in the way (the logs stay inside OUTDIR; remove it)"
  mkdir -p "$1/logs"
}
open_log() {  # NAME: the new log on file descriptor 3
  set -o noclobber
  { exec 3>"$1"; } 2>/dev/null || die "$1: cannot create the log (something appeared at its name; remove it)"
  set +o noclobber
}

[ $# -ge 1 ] || die "usage: sbatch --array=0-N-1 render-array.sbatch OUTDIR [SCENE] [PATH] [render options...]"
outdir=$1
shift
case "$outdir" in
  -*) die "OUTDIR comes first (got option '$outdir')" ;;
  *.mp4|*.mkv|*.mov|*.webm|*.MP4|*.MKV|*.MOV|*.WEBM)
    die "OUTDIR '$outdir' is a video name: chunks write frames; make the video with 'flythrough encode' afterwards" ;;
esac
inputs=()
while [ $# -gt 0 ] && [ ${#inputs[@]} -lt 2 ] && [ "${1#-}" = "$1" ]; do
  inputs+=("$1")
  shift
done
options=("$@")
skip_given=0
for a in "${options[@]}"; do
  case "$a" in
    -o|--output|--output=*|-o?*) die "give OUTDIR as the first argument, not -o ('$a')" ;;
    --chunk|--chunk=*) die "this script sets --chunk from the array task; remove '$a'" ;;
    --quiet) die "--quiet would drop the summary line from the chunk log; remove it" ;;
    --skip-existing) skip_given=1 ;;
  esac
done

[ -n "${SLURM_ARRAY_TASK_ID:-}" ] && [ -n "${SLURM_ARRAY_TASK_COUNT:-}" ] ||
  die "not an array task: submit with sbatch --array=0-N-1 (SLURM_ARRAY_TASK_ID/COUNT unset)"
index=$SLURM_ARRAY_TASK_ID
count=${FLYTHROUGH_CHUNKS:-$SLURM_ARRAY_TASK_COUNT}
[ "$index" -lt "$count" ] || die "array task $index is past the chunk count $count; use --array=0-$((count - 1))"

flythrough=${FLYTHROUGH:-$(command -v flythrough || true)}
[ -n "$flythrough" ] && [ -x "$flythrough" ] || die "flythrough not found: put it on PATH or set FLYTHROUGH"

export LP_NUM_THREADS=${LP_NUM_THREADS:-${SLURM_CPUS_PER_TASK:-2}}

log_folder "$outdir"
log=$outdir/logs/chunk-$index.log
check_log_name "$log"
check_log_name "$log.prev"
if [ -f "$log" ]; then mv -fT "$log" "$log.prev"; fi
open_log "$log"
extra=(--chunk "$index/$count")
[ "$skip_given" -eq 1 ] || extra+=(--skip-existing)
cmd=("$flythrough" render "${inputs[@]}" -o "$outdir" "${options[@]}" "${extra[@]}")
echo "render-array: job ${SLURM_ARRAY_JOB_ID:-?}_$index on $(hostname -s), restart ${SLURM_RESTART_COUNT:-0}," \
  "LP_NUM_THREADS=$LP_NUM_THREADS: ${cmd[*]}"
rc=0
"${cmd[@]}" >&3 2>&3 || rc=$?
exec 3>&-
tail -n 1 "$log"
[ "$rc" -eq 0 ] && exit 0
echo "render-array: chunk $index/$count failed (exit $rc); log: $log" >&2
if [ "$rc" -eq 1 ] && [ "${SLURM_RESTART_COUNT:-0}" -lt "${FLYTHROUGH_MAX_REQUEUES:-2}" ]; then
  echo "render-array: requeueing ${SLURM_ARRAY_JOB_ID}_$index" >&2
  scontrol requeue "${SLURM_ARRAY_JOB_ID}_$index" || true
fi
exit "$rc"
