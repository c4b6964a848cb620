#!/usr/bin/env bash
# Submits a fly-through to Slurm as N chunks plus a finishing job, and prints both job ids.
#
# Usage:
#   scripts/slurm/submit.sh OUTDIR [SCENE] [PATH] --chunks N [render options...]
#
# e.g. scripts/slurm/submit.sh /shared/out scene.glb path.json --chunks 32 --size 3840x2160
# Submits render-array.sbatch as an array of N tasks (chunk I renders the I-th of N contiguous, near-equal
# parts of the frame set) and finish.sbatch (verify, then OUTDIR.mp4 when `flythrough encode` exists)
# with --dependency=afterok on the array. Prints, on stdout, one line each:
#   array_job=ID
#   finish_job=ID
# Other sbatch settings come from sbatch's input environment variables (SBATCH_PARTITION,
# SBATCH_TIMELIMIT, SBATCH_ACCOUNT, ...); CPUs per task from FLYTHROUGH_CPUS_PER_TASK=C (default: the
# scripts' 2). If a task fails for good, Slurm cancels the finishing job (--kill-on-invalid-dep):
# re-run that chunk (render-array.sbatch's header says how), then run `flythrough verify` yourself.
# The jobs run in the current folder and inherit this environment (PATH, FLYTHROUGH, LP_NUM_THREADS).
set -euo pipefail

die() { echo "submit: $*" >&2; exit 2; }
usage="usage: $0 OUTDIR [SCENE] [PATH] --chunks N [render options...]"

here=$(cd "$(dirname "$0")" && pwd)
[ $# -ge 1 ] || die "$usage"
outdir=$1
shift
inputs=()
while [ $# -gt 0 ] && [ ${#inputs[@]} -lt 2 ] && [ "${1#-}" = "$1" ]; do
  inputs+=("$1")
  shift
done
chunks=""
options=()
while [ $# -gt 0 ]; do
  case "$1" in
    --chunks) [ $# -ge 2 ] || die "--chunks needs a number"; chunks=$2; shift 2 ;;
    --chunks=*) chunks=${1#--chunks=}; shift ;;
    *) options+=("$1"); shift ;;
  esac
done
[ -n "$chunks" ] || die "--chunks N is required; $usage"
[[ "$chunks" =~ ^[1-9][0-9]*$ ]] || die "--chunks wants a positive whole number, not '$chunks'"
command -v sbatch >/dev/null || die "sbatch not found (is this a Slurm login node?)"

cpus=()
[ -z "${FLYTHROUGH_CPUS_PER_TASK:-}" ] || cpus=(--cpus-per-task="$FLYTHROUGH_CPUS_PER_TASK")
array_job=$(sbatch --parsable "${cpus[@]}" --array="0-$((chunks - 1))" \
  "$here/render-array.sbatch" "$outdir" "${inputs[@]}" "${options[@]}")
array_job=${array_job%%;*}
finish_job=$(sbatch --parsable "${cpus[@]}" --dependency="afterok:$array_job" --kill-on-invalid-dep=yes \
  "$here/finish.sbatch" "$outdir" "${inputs[@]}")
finish_job=${finish_job%%;*}
echo "array_job=$array_job"
echo "finish_job=$finish_job"
echo "submit: $chunks chunks as job $array_job (logs: $outdir/logs/chunk-I.log); verify (and video) as job $finish_job" >&2
