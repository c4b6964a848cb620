#!/usr/bin/env bash
# The render farm, proven on a real scheduler: a one-node Slurm cluster on this machine renders the
# default fly-through as a 4-task array and must write the same bytes as one local render, also when a
# task is killed midway and resubmitted.
#
#   bash tests/farm/farm_test.sh FLYTHROUGH_EXE SOURCE_DIR   # CTest: ctest -L farm
#
# Exit 0 pass, 1 fail, 77 skipped (not root, or slurm-wlm/munge not installed). The cluster is started
# with scripts/slurm/local-cluster.sh and stopped on every exit, pass or fail, unless it was already
# running before the test (then it is someone's and stays). Environment: FARM_TEST_WAIT_S (default 300)
# bounds each wait for jobs; FARM_TEST_KEEP=1 keeps the temporary folder.
set -euo pipefail

readonly SKIP=77
[ $# -eq 2 ] || { echo "usage: $0 FLYTHROUGH_EXE SOURCE_DIR" >&2; exit 2; }
ft=$(realpath "$1")
src=$(realpath "$2")
slurm=$src/scripts/slurm
wait_s=${FARM_TEST_WAIT_S:-300}
# The frames every run here renders: the default scene and path, small, 4 chunks of 30.
readonly chunks=4
render_opts=(--size 160x90 --frames 0-119)

say() { echo "farm_test: $*"; }
fail() { echo "farm_test: FAIL: $*" >&2; exit 1; }

if [ "$(id -u)" -ne 0 ]; then say "skipped: needs root to start munged, slurmctld and slurmd"; exit $SKIP; fi
for cmd in munged slurmctld slurmd sbatch scontrol sinfo; do
  command -v "$cmd" >/dev/null || { say "skipped: $cmd not installed (scripts/install-deps.sh)"; exit $SKIP; }
done
[ -x "$ft" ] || fail "no flythrough at $ft"
"$ft" render --help | grep -- --chunk >/dev/null ||
  fail "this flythrough has no 'render --chunk I/N' (issue 14): build it first, or configure with -DFLYTHROUGH_FARM_TESTS=OFF"
"$ft" verify --help >/dev/null 2>&1 ||
  fail "this flythrough has no 'verify' command (issue 14): build it first, or configure with -DFLYTHROUGH_FARM_TESTS=OFF"

work=$(mktemp -d /tmp/flythrough-farm-test.XXXXXX)
chmod 755 "$work"
stop_cluster=0
cleanup() {
  local rc=$?
  [ "$stop_cluster" -eq 0 ] || bash "$slurm/local-cluster.sh" stop || true
  if [ "${FARM_TEST_KEEP:-0}" = 1 ] || [ "$rc" -ne 0 ]; then say "kept $work"; else rm -rf "$work"; fi
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 143' TERM INT

if bash "$slurm/local-cluster.sh" status >/dev/null 2>&1; then
  say "using the local cluster already running"
else
  stop_cluster=1
  bash "$slurm/local-cluster.sh" start
fi
# The jobs inherit this environment: they run this build's binary, not one on PATH.
export FLYTHROUGH=$ft
cd "$work"

# Prints "TASK STATE" for each task of array job $1, sorted by task.
task_states() {
  scontrol -o show job "$1" | awk '{
    t = ""; s = ""
    for (i = 1; i <= NF; i++) {
      if ($i ~ /^ArrayTaskId=/) t = substr($i, 13)
      if ($i ~ /^JobState=/) s = substr($i, 10)
    }
    print t, s }' | sort -n
}

# Waits until every job in $@ (array or not) has left PENDING/RUNNING/COMPLETING states.
wait_done() {
  local deadline=$(( $(date +%s) + wait_s )) busy
  while :; do
    busy=$(for j in "$@"; do scontrol -o show job "$j"; done | grep -cE 'JobState=(PENDING|RUNNING|CONFIGURING|COMPLETING|REQUEUED|RESIZING|SUSPENDED)' || true)
    [ "$busy" -eq 0 ] && return 0
    [ "$(date +%s)" -lt "$deadline" ] || { squeue; fail "jobs $* not done after $wait_s s"; }
    sleep 1
  done
}

expect_all_completed() {
  local job=$1 states
  states=$(task_states "$job")
  echo "$states" | sed "s/^/farm_test:   job $job task /"
  [ "$(echo "$states" | grep -c ' COMPLETED$')" -eq "$chunks" ] ||
    fail "job $job: not every one of $chunks tasks COMPLETED"
}

# Every file of the local render (frames, cameras.json, sequence.json) must be in $1 with the same bytes,
# and $1 must have no frame the local render lacks.
expect_same_as_local() {
  local dir=$1 f n=0
  for f in "$work/local"/*; do
    [ -f "$f" ] || continue
    cmp "$f" "$dir/$(basename "$f")" || fail "$dir/$(basename "$f") differs from the local render"
    n=$((n + 1))
  done
  for f in "$dir"/frame_*; do
    [ -e "$work/local/$(basename "$f")" ] || fail "$f: a frame the local render did not write"
  done
  say "$dir: all $n files byte-identical to the local render"
}

expect_logs() {
  local dir=$1 i last
  for i in $(seq 0 $((chunks - 1))); do
    last=$(tail -n 1 "$dir/logs/chunk-$i.log")
    [[ "$last" =~ [0-9]+\ frames\ in\ [0-9.]+\ s\ \([0-9.]+\ fps\) ]] ||
      fail "$dir/logs/chunk-$i.log does not end with the summary line (it ends: $last)"
  done
}

say "local reference render"
"$ft" render -o "$work/local" "${render_opts[@]}" --quiet

say "1. submit.sh: $chunks-task array and the finishing job"
ids=$(bash "$slurm/submit.sh" "$work/a" --chunks "$chunks" "${render_opts[@]}")
array_job=$(echo "$ids" | sed -n 's/^array_job=//p')
finish_job=$(echo "$ids" | sed -n 's/^finish_job=//p')
[ -n "$array_job" ] && [ -n "$finish_job" ] || fail "submit.sh printed no job ids: $ids"
begin=$(date +%s)
wait_done "$array_job" "$finish_job"
say "array and finish done in $(( $(date +%s) - begin )) s"
expect_all_completed "$array_job"
scontrol -o show job "$finish_job" | grep -q 'JobState=COMPLETED' ||
  { cat "$work/a/logs/finish.log" || true; fail "finish job $finish_job did not complete"; }
"$ft" verify "$work/a" || fail "verify $work/a: exit $?"
expect_logs "$work/a"
expect_same_as_local "$work/a"
# The finishing job made the video of the whole job (`flythrough encode`): every frame in it.
video_frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames \
  -of csv=p=0 "$work/a.mp4") || fail "finish job wrote no playable $work/a.mp4"
local_frames=$(find "$work/local" -name 'frame_*.png' | wc -l)
[ "$video_frames" -eq "$local_frames" ] || fail "$work/a.mp4 holds $video_frames frames, the job $local_frames"
say "finish job: $work/a.mp4 holds all $video_frames frames"

say "2. kill a task midway, resubmit it"
array_job=$(sbatch --parsable --array="0-$((chunks - 1))" "$slurm/render-array.sbatch" "$work/b" "${render_opts[@]}")
array_job=${array_job%%;*}
victim=1
first=$(printf "%s/frame_%05d.png" "$work/b" $((120 / chunks * victim)))
last=$(printf "%s/frame_%05d.png" "$work/b" $((120 / chunks * (victim + 1) - 1)))
deadline=$(( $(date +%s) + wait_s ))
until [ -f "$first" ]; do
  [ "$(date +%s)" -lt "$deadline" ] || fail "task $victim never wrote $first"
  sleep 0.05
done
scancel "${array_job}_$victim"
say "cancelled ${array_job}_$victim after it wrote $(basename "$first")"
deadline=$(( $(date +%s) + 60 ))
until scontrol -o show job "${array_job}_$victim" | grep -q 'JobState=CANCELLED'; do
  [ "$(date +%s)" -lt "$deadline" ] || fail "task ${array_job}_$victim not CANCELLED 60 s after scancel"
  sleep 0.2
done
[ ! -f "$last" ] || fail "task $victim finished its chunk before the cancel reached it: not a midway kill"
"$ft" verify "$work/b" >/dev/null && fail "verify called $work/b complete with chunk $victim cut short"
say "verify reports $work/b incomplete, as it should"
# Resubmit the task in place: it keeps its array index and count, and --skip-existing resumes it.
# A requeued job waits 120 s (Slurm's requeue delay) unless told to start now.
scontrol requeue "${array_job}_$victim"
scontrol update JobId="${array_job}_$victim" StartTime=now
wait_done "$array_job"
expect_all_completed "$array_job"
"$ft" verify "$work/b" || fail "verify $work/b after the resubmit: exit $?"
expect_logs "$work/b"
expect_same_as_local "$work/b"
say "PASS"
