#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, in a folder of its own, for tests and for trying the
# cluster path without one: munged, slurmctld and slurmd started as plain processes (no systemd),
# every file (configuration, munge key and socket, state, logs, pids) under DIR.
# Usage: scripts/slurm/local-cluster.sh start DIR   -> prints "export SLURM_CONF=DIR/slurm.conf"
#        scripts/slurm/local-cluster.sh stop DIR    (stops them by their own pids)
# Needs Debian's slurmctld, slurmd, slurm-client and munge (scripts/setup.sh installs them) and
# root (slurmd starts jobs as their users). Facts and pitfalls: ../shared/SLURM.md.
set -euo pipefail
cmd="${1:-}"
dir="${2:-}"
if [ -z "$cmd" ] || [ -z "$dir" ]; then sed -n '5,7p' "$0" >&2; exit 2; fi

stop() {
  for name in slurmd slurmctld munged; do
    local pidfile="$dir/$name.pid"
    [ -f "$pidfile" ] || continue
    local pid
    pid="$(cat "$pidfile")"
    if kill -0 "$pid" 2>/dev/null; then
      kill "$pid" 2>/dev/null || true
      for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -9 "$pid" 2>/dev/null || true
    fi
    rm -f "$pidfile"
  done
}

start() {
  for tool in munged slurmctld slurmd sbatch sinfo; do
    command -v "$tool" >/dev/null || { echo "local-cluster.sh: no $tool (scripts/setup.sh installs slurm and munge)" >&2; exit 1; }
  done
  [ "$(id -u)" = 0 ] || { echo "local-cluster.sh: run as root (slurmd starts jobs as their users)" >&2; exit 1; }
  mkdir -p "$dir/munge" "$dir/state" "$dir/spool" "$dir/logs"
  dir="$(cd "$dir" && pwd)"
  chmod 0711 "$dir/munge"
  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
  chmod 0400 "$dir/munge/munge.key"
  munged --socket="$dir/munge/munge.socket" --key-file="$dir/munge/munge.key" \
    --pid-file="$dir/munged.pid" --log-file="$dir/logs/munged.log" \
    --seed-file="$dir/munge/munged.seed" --force
  # Ports of its own, so that it does not meet another Slurm on the machine.
  local port=$((20000 + RANDOM % 20000))
  local node
  node="$(slurmd -C | head -1 | sed 's/^NodeName=[^ ]*//; s/UpTime=.*//')"
  cat > "$dir/slurm.conf" <<CONF
ClusterName=orangesim
SlurmctldHost=localhost
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/logs/slurmctld.log
SlurmdLogFile=$dir/logs/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
SchedulerParameters=batch_sched_delay=0
DependencyParameters=kill_invalid_depend
JobCompType=jobcomp/filetxt
JobCompLoc=$dir/logs/jobcomp.txt
ReturnToService=2
NodeName=localhost NodeAddr=127.0.0.1 $node State=UNKNOWN
PartitionName=local Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF="$dir/slurm.conf"
  slurmctld -f "$SLURM_CONF"
  slurmd -f "$SLURM_CONF" -N localhost  # this node by the configuration's name, whatever the hostname
  for _ in $(seq 1 100); do
    if [ "$(sinfo -h -o %T 2>/dev/null | head -1)" = idle ]; then
      echo "export SLURM_CONF=$SLURM_CONF"
      return 0
    fi
    sleep 0.1
  done
  echo "local-cluster.sh: the node did not become idle in 10 s; logs in $dir/logs" >&2
  sinfo -N -l >&2 || true
  tail -5 "$dir/logs/slurmctld.log" "$dir/logs/slurmd.log" >&2 || true
  stop
  exit 1
}

case "$cmd" in
  start) start ;;
  stop) stop ;;
  *) echo "local-cluster.sh: unknown command '$cmd' (start or stop)" >&2; exit 2 ;;
esac
