#!/usr/bin/env bash
# The farm scripts' logs and requeue rule without Slurm (label robustness; farm_test.sh needs the
# daemons): render-array.sbatch and finish.sbatch run as plain bash with the array variables set,
# a stub for flythrough ($FLYTHROUGH) and one for scontrol on PATH. A symbolic link (dangling or
# not), FIFO or folder at a log's name, or a link at OUTDIR/logs, must be refused with exit 2 and
# nothing written outside OUTDIR; exit 2 from flythrough is never requeued, exit 1 is.
#   bash tests/farm/logs_test.sh SOURCE_DIR
set -uo pipefail
src=${1:?usage: logs_test.sh SOURCE_DIR}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

mkdir -p "$work/bin"
cat >"$work/bin/flythrough" <<'STUB'
#!/usr/bin/env bash
# Prints its arguments and exits $STUB_RC; `encode --help` prints encode's usage as the real one does.
if [ "${1:-}" = encode ] && [ "${2:-}" = --help ]; then echo "Usage: flythrough encode DIR -o OUT"; exit 0; fi
echo "stub $*"
exit "${STUB_RC:-0}"
STUB
cat >"$work/bin/scontrol" <<'STUB'
#!/usr/bin/env bash
echo "$*" >>"$SCONTROL_LOG"
STUB
chmod +x "$work/bin/flythrough" "$work/bin/scontrol"
export PATH="$work/bin:$PATH" FLYTHROUGH="$work/bin/flythrough" SCONTROL_LOG="$work/scontrol.log"

# render-array.sbatch OUTDIR as task 0 of 1; stdout+stderr in $work/out, exit status returned.
array() {
  SLURM_ARRAY_TASK_ID=0 SLURM_ARRAY_TASK_COUNT=1 SLURM_ARRAY_JOB_ID=7 SLURM_RESTART_COUNT=0 \
    timeout 20 bash "$src/scripts/slurm/render-array.sbatch" "$@" >"$work/out" 2>&1
}
finish() { timeout 20 bash "$src/scripts/slurm/finish.sbatch" "$@" >"$work/out" 2>&1; }
expect() {  # CASE WANTED_RC GOT_RC [TEXT the output must contain]
  [ "$3" -eq "$2" ] || fail "$1: exit $3, expected $2: $(cat "$work/out")"
  [ -z "${4:-}" ] || grep -qF -- "$4" "$work/out" || fail "$1: output lacks '$4': $(cat "$work/out")"
}
fresh() { rm -rf "$work/out_dir" "$work/outside"; mkdir -p "$work/out_dir/logs" "$work/outside"; }
logs=$work/out_dir/logs

# A good run, then a second one: the first log is kept as .prev.
fresh
array "$work/out_dir"; expect "good run" 0 $?
grep -q "stub render" "$logs/chunk-0.log" || fail "good run: no log"
array "$work/out_dir"; expect "second run" 0 $?
[ -f "$logs/chunk-0.log.prev" ] || fail "second run: no chunk-0.log.prev"

# A dangling link at chunk-0.log: refused, its target never created.
fresh
ln -s "$work/outside/planted.log" "$logs/chunk-0.log"
array "$work/out_dir"; expect "dangling link" 2 $? "chunk-0.log: a symbolic link is in the way"
[ ! -e "$work/outside/planted.log" ] || fail "dangling link: wrote outside OUTDIR"

# A link to a file outside: refused, the file unchanged.
fresh
echo keep >"$work/outside/victim"
ln -s "$work/outside/victim" "$logs/chunk-0.log"
array "$work/out_dir"; expect "link to a file" 2 $? "a symbolic link is in the way"
[ "$(cat "$work/outside/victim")" = keep ] || fail "link to a file: its target changed"

# A link at chunk-0.log.prev (the old log would be moved onto it), a FIFO, a folder.
fresh
echo old >"$logs/chunk-0.log"
ln -s "$work/outside/victim" "$logs/chunk-0.log.prev"
array "$work/out_dir"; expect "link at .prev" 2 $? "chunk-0.log.prev: a symbolic link is in the way"
fresh
mkfifo "$logs/chunk-0.log"
array "$work/out_dir"; expect "FIFO" 2 $? "chunk-0.log: a FIFO is in the way"
fresh
mkdir "$logs/chunk-0.log"
array "$work/out_dir"; expect "folder" 2 $? "chunk-0.log: a folder is in the way"

# OUTDIR/logs a link to a folder outside.
rm -rf "$work/out_dir" "$work/outside"; mkdir -p "$work/out_dir" "$work/outside"
ln -s "$work/outside" "$work/out_dir/logs"
array "$work/out_dir"; expect "logs link" 2 $? "logs: a symbolic link is in the way"
[ -z "$(ls -A "$work/outside")" ] || fail "logs link: wrote outside OUTDIR"

# Requeue: exit 2 (bad input, an output in the way) never, exit 1 once.
fresh
rm -f "$SCONTROL_LOG"
STUB_RC=2 array "$work/out_dir"; expect "exit 2" 2 $?
[ ! -e "$SCONTROL_LOG" ] || fail "exit 2 was requeued: $(cat "$SCONTROL_LOG")"
STUB_RC=1 array "$work/out_dir"; expect "exit 1" 1 $? "requeueing 7_0"
grep -qx "requeue 7_0" "$SCONTROL_LOG" 2>/dev/null || fail "exit 1 was not requeued"

# finish.sbatch: a link at finish.log is refused; a good run logs verify and encode.
fresh
echo keep >"$work/outside/victim"
ln -s "$work/outside/victim" "$logs/finish.log"
finish "$work/out_dir"; expect "finish link" 2 $? "finish.log: a symbolic link is in the way"
[ "$(cat "$work/outside/victim")" = keep ] || fail "finish link: its target was truncated or rewritten"
fresh
echo "old text" >"$logs/finish.log"
finish "$work/out_dir"; expect "finish good" 0 $? "finish: wrote"
grep -q "stub verify" "$logs/finish.log" && grep -q "stub encode" "$logs/finish.log" || fail "finish good: log"
! grep -q "old text" "$logs/finish.log" || fail "finish good: the old log was not replaced"

[ "$failures" -eq 0 ] && echo "logs_test: all cases passed"
exit $((failures > 0))
