#!/usr/bin/env bash
# The finishing job of a farm render: checks the sequence, then makes the video when flythrough can.
#
# Usage (scripts/slurm/submit.sh submits it after the array, with --dependency=afterok:ARRAY_ID):
#   sbatch --dependency=afterok:ARRAY_ID scripts/slurm/finish.sbatch OUTDIR [SCENE] [PATH]
#
# Runs `flythrough verify OUTDIR [SCENE] [PATH]` (exit 0 complete, 1 incomplete: it prints the missing
# or broken frames as one --frames spec to re-run, 2 cannot check), then, only when the sequence is
# complete and this flythrough has an encoder (`flythrough encode --help` exits 0 and prints encode's
# own usage: CLI11 answers `flythrough NOSUCHCOMMAND --help` with the top-level help and exit 0),
# `flythrough encode OUTDIR -o OUTDIR.mp4`. Both logs go to OUTDIR/logs/finish.log.
# flythrough is $FLYTHROUGH when set, else the first one on PATH. Exit status: verify's, else encode's.
#SBATCH --job-name=flythrough-finish
#SBATCH --cpus-per-task=2
#SBATCH --ntasks=1
#SBATCH --output=slurm-%j.out
set -euo pipefail

die() { echo "finish: $*" >&2; exit 2; }

[ $# -ge 1 ] && [ $# -le 3 ] || die "usage: sbatch finish.sbatch OUTDIR [SCENE] [PATH]"
outdir=${1%/}
flythrough=${FLYTHROUGH:-$(command -v flythrough || true)}
[ -n "$flythrough" ] && [ -x "$flythrough" ] || die "flythrough not found: put it on PATH or set FLYTHROUGH"
export LP_NUM_THREADS=${LP_NUM_THREADS:-${SLURM_CPUS_PER_TASK:-2}}

mkdir -p "$outdir/logs"
log=$outdir/logs/finish.log
: >"$log"
rc=0
"$flythrough" verify "$@" >>"$log" 2>&1 || rc=$?
cat "$log"
if [ "$rc" -ne 0 ]; then
  echo "finish: verify exit $rc: $outdir is not complete; re-run the frames it lists" >&2
  exit "$rc"
fi
has_encode() {
  local help
  help=$("$flythrough" encode --help 2>/dev/null) || return 1
  grep -q '^Usage: .*encode' <<<"$help"
}
if has_encode; then
  "$flythrough" encode "$outdir" -o "$outdir.mp4" >>"$log" 2>&1 || rc=$?
  tail -n 1 "$log"
  [ "$rc" -eq 0 ] && echo "finish: wrote $outdir.mp4"
else
  echo "finish: this flythrough has no encode command; frames are in $outdir"
fi
exit "$rc"
