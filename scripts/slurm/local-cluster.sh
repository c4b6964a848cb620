#!/usr/bin/env bash
# A real one-node Slurm cluster on this machine, for the farm tests and for trying docs/farm.md.
#
#   sudo scripts/slurm/local-cluster.sh start   # munged + slurmctld + slurmd; returns once sinfo shows the node idle
#   sinfo; sbatch ...; scontrol -o show job ...  # no SLURM_CONF needed: the config is /etc/slurm/slurm.conf
#   sudo scripts/slurm/local-cluster.sh stop    # stops what start started, and only that
#   scripts/slurm/local-cluster.sh status       # exit 0 when the node is up
#
# Needs root and Debian 12's slurm-wlm and munge (scripts/install-deps.sh installs them); works without
# systemd or cgroups (proctrack/linuxproc, task/none) and without an accounting database, so finished jobs
# are seen through `scontrol show job`, kept MinJobAge (600 s) after they end. One node, sized from nproc
# and /proc/meminfo; daemon state, logs and pid files live in a fresh temporary folder named in RECORD.
# Both commands are idempotent: start on a running cluster and stop on a stopped one do nothing.
# Environment: FLYTHROUGH_SLURM_WAIT_S (default 60) bounds the wait for the idle node.
set -euo pipefail

readonly CONF=/etc/slurm/slurm.conf
readonly RECORD=/run/flythrough-local-cluster  # STATE=..., STARTED=..., CONF_BACKUP=...
readonly MARKER="# Written by flythrough scripts/slurm/local-cluster.sh"
readonly MUNGE_SOCKET=/run/munge/munge.socket.2
wait_s=${FLYTHROUGH_SLURM_WAIT_S:-60}

die() { echo "local-cluster: $*" >&2; exit 1; }
say() { echo "local-cluster: $*"; }

# True when the pid in file $1 names a live process whose command is $2.
alive() {
  local pid
  [ -s "$1" ] || return 1
  pid=$(cat "$1")
  [ -r "/proc/$pid/comm" ] && [ "$(cat "/proc/$pid/comm")" = "$2" ]
}

node_state() { sinfo -h -N -o %T 2>/dev/null | head -n 1; }

write_conf() {
  local state=$1 host cpus mem_mb
  host=$(hostname -s)
  cpus=$(nproc)
  # Leave 10% of memory to the system; slurmd drains a node that reports less than RealMemory.
  mem_mb=$(awk '/^MemTotal:/ { printf "%d", $2 / 1024 * 0.9 }' /proc/meminfo)
  mkdir -p "$(dirname "$CONF")"
  if [ -e "$CONF" ] && ! grep -qF "$MARKER" "$CONF"; then
    cp -p "$CONF" "$state/slurm.conf.before"
    echo "CONF_BACKUP=$state/slurm.conf.before" >>"$RECORD"
  fi
  cat >"$CONF.tmp" <<EOF
$MARKER start; removed by its stop.
# State, logs and pid files: $state
ClusterName=flythrough-local
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
StateSaveLocation=$state/slurmctld
SlurmdSpoolDir=$state/slurmd
SlurmctldPidFile=$state/slurmctld.pid
SlurmdPidFile=$state/slurmd.pid
SlurmctldLogFile=$state/slurmctld.log
SlurmdLogFile=$state/slurmd.log
# No systemd, no cgroups: track job processes through /proc and bind no tasks.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
# No accounting database: scontrol show job is the record, kept 600 s after a job ends.
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MinJobAge=600
ReturnToService=2
SlurmdTimeout=60
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
  mv "$CONF.tmp" "$CONF"
}

start() {
  [ "$(id -u)" -eq 0 ] || die "start needs root"
  for cmd in munged slurmctld slurmd sinfo; do
    command -v "$cmd" >/dev/null || die "$cmd not found; install slurm-wlm and munge (scripts/install-deps.sh)"
  done
  if [ -f "$RECORD" ]; then
    # shellcheck disable=SC1090
    . "$RECORD"
    if alive "$STATE/slurmctld.pid" slurmctld && alive "$STATE/slurmd.pid" slurmd; then
      say "already running (state in $STATE)"
      wait_idle
      return
    fi
    say "a previous start is half up; stopping it first"
    stop
  fi

  local begin state started=""
  begin=$(date +%s.%N)
  state=$(mktemp -d /tmp/flythrough-slurm.XXXXXX)
  STATE=$state
  chmod 755 "$state"
  mkdir -p "$state/slurmctld" "$state/slurmd"
  echo "STATE=$state" >"$RECORD"

  # munged: reuse one that already answers (someone else's: not ours to stop), else start our own.
  if munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
    say "munged already running; using it"
  else
    mkdir -p "$(dirname "$MUNGE_SOCKET")"
    # --force: munged refuses to run as root, and /etc/munge belongs to the munge user.
    munged --force --socket="$MUNGE_SOCKET" --pid-file="$state/munged.pid" \
      --log-file="$state/munged.log" --seed-file="$state/munged.seed"
    started="munged"
  fi
  echo "STARTED=\"$started\"" >>"$RECORD"

  write_conf "$state"
  slurmctld -i
  started="$started slurmctld"
  echo "STARTED=\"$started\"" >>"$RECORD"
  slurmd
  started="$started slurmd"
  echo "STARTED=\"$started\"" >>"$RECORD"
  wait_idle
  say "up in $(awk -v b="$begin" -v e="$(date +%s.%N)" 'BEGIN { printf "%.1f", e - b }') s:" \
    "node $(hostname -s), $(nproc) CPUs, state in $state"
}

wait_idle() {
  local deadline=$(( $(date +%s) + wait_s )) s
  while :; do
    s=$(node_state)
    case "$s" in
      idle|mixed|allocated) return 0 ;;
    esac
    [ "$(date +%s)" -lt "$deadline" ] || die "node not idle after ${wait_s} s (state '${s:-none}'); logs in ${STATE:-?}"
    sleep 0.5
  done
}

# Sends TERM to the process in pid file $1 (named $2), waits up to 10 s, then KILL.
stop_one() {
  local pidfile=$1 name=$2 pid i
  alive "$pidfile" "$name" || return 0
  pid=$(cat "$pidfile")
  kill "$pid" 2>/dev/null || true
  for i in $(seq 1 100); do
    [ -d "/proc/$pid" ] || return 0
    sleep 0.1
  done
  kill -9 "$pid" 2>/dev/null || true
}

stop() {
  [ "$(id -u)" -eq 0 ] || die "stop needs root"
  if [ ! -f "$RECORD" ]; then
    say "not running"
    return 0
  fi
  local STATE="" STARTED="" CONF_BACKUP=""
  # shellcheck disable=SC1090
  . "$RECORD"
  # Cancel the cluster's jobs first (it is ours, so they are too), then stop the daemons; a slurmstepd
  # left over is ours when it holds a socket in our SlurmdSpoolDir.
  if case " $STARTED " in *" slurmctld "*) alive "$STATE/slurmctld.pid" slurmctld ;; *) false ;; esac; then
    scancel --quiet --full --user=root 2>/dev/null || true
    local i
    for i in $(seq 1 50); do
      [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
      sleep 0.2
    done
  fi
  case " $STARTED " in *" slurmd "*) stop_one "$STATE/slurmd.pid" slurmd ;; esac
  local pid
  for pid in $(pgrep -x slurmstepd || true); do
    if ls -l "/proc/$pid/fd" 2>/dev/null | grep -qF "$STATE/"; then kill -9 "$pid" 2>/dev/null || true; fi
  done
  case " $STARTED " in *" slurmctld "*) stop_one "$STATE/slurmctld.pid" slurmctld ;; esac
  case " $STARTED " in *" munged "*) stop_one "$STATE/munged.pid" munged ;; esac
  if [ -f "$CONF" ] && grep -qF "$MARKER" "$CONF"; then
    if [ -n "$CONF_BACKUP" ] && [ -f "$CONF_BACKUP" ]; then cp -p "$CONF_BACKUP" "$CONF"; else rm -f "$CONF"; fi
  fi
  case "$STATE" in /tmp/flythrough-slurm.*) rm -rf "$STATE" ;; esac
  rm -f "$RECORD"
  say "stopped${STARTED:+ ($STARTED)}"
}

status() {
  [ -f "$RECORD" ] || { say "not running"; return 1; }
  # shellcheck disable=SC1090
  . "$RECORD"
  say "state in $STATE; started: $STARTED; node: $(node_state)"
  [ -n "$(node_state)" ]
}

case "${1:-}" in
  start) start ;;
  stop) stop ;;
  status) status ;;
  *) echo "usage: $0 start|stop|status" >&2; exit 2 ;;
esac
