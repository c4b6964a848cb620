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
# `flythrough encode OUTDIR -o OUTDIR.mp4`. Both logs go to OUTDIR/logs/finish.log, a new regular file:
# a symbolic link, FIFO, device or folder at that name, or a link at OUTDIR/logs, is refused (exit 2).
# flythrough is $FLYTHROUGH when set, else the first one on PATH. Exit status: verify's, else encode's.
#SBATCH --job-name=flythrough-finish
#SBATCH --cpus-per-task=2
#SBATCH --ntasks=1
#SBATCH --output=slurm-%j.out
set -euo pipefail

die() { echo "finish: $*" >&2; exit 2; }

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

[ $# -ge 1 ] && [ $# -le 3 ] || die "usage: sbatch finish.sbatch OUTDIR [SCENE] [PATH]"
outdir=${1%/}
flythrough=${FLYTHROUGH:-$(command -v flythrough || true)}
[ -n "$flythrough" ] && [ -x "$flythrough" ] || die "flythrough not found: put it on PATH or set FLYTHROUGH"
export LP_NUM_THREADS=${LP_NUM_THREADS:-${SLURM_CPUS_PER_TASK:-2}}

log_folder "$outdir"
log=$outdir/logs/finish.log
check_log_name "$log"
rm -f "$log"  # a regular file (checked): the log starts empty, as a new file
open_log "$log"
rc=0
"$flythrough" verify "$@" >&3 2>&3 || rc=$?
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
  "$flythrough" encode "$outdir" -o "$outdir.mp4" >&3 2>&3 || rc=$?
  tail -n 1 "$log"
  [ "$rc" -eq 0 ] && echo "finish: wrote $outdir.mp4"
else
  echo "finish: this flythrough has no encode command; frames are in $outdir"
fi
exit "$rc"
