#!/usr/bin/env bash
# A one-node Slurm on this machine, for trying `ccpilot sweep --slurm` and for
# the tests: munged, slurmctld and slurmd from Debian's munge and slurm-wlm,
# started as plain daemons (no systemd, no cgroups) with their key, config,
# state, logs and pid files all in DIR, and stopped by their pids.
#
#   scripts/slurm-local.sh start [DIR]   then: export SLURM_CONF=DIR/slurm.conf
#   scripts/slurm-local.sh status [DIR]  exit 0 when all three daemons run
#   scripts/slurm-local.sh stop [DIR]    cancels the jobs, stops the daemons
#
# DIR defaults to /tmp/ccpilot-slurm. Each start picks two free TCP ports, so
# clusters in different DIRs (a second test running at the same time, a stale
# one from an earlier run) do not meet; a start in a DIR whose daemons still
# run stops them first. Needs root: slurmd runs jobs as their submitting user.
set -euo pipefail

usage() {
  echo "usage: $0 start|stop|status [DIR]" >&2
  exit 2
}
[ $# -ge 1 ] && [ $# -le 2 ] || usage
command=$1
dir=$(realpath -m "${2:-/tmp/ccpilot-slurm}")
conf=$dir/slurm.conf
daemons=(slurmd slurmctld munged)  # stop order: the node, the controller, then authentication
export SLURM_CONF=$conf

pid_of() { cat "$dir/run/$1.pid" 2>/dev/null || true; }
# Running, and ours: a pid file outliving its daemon may name an unrelated process by now.
alive() {
  local pid
  pid=$(pid_of "$1")
  [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null && tr '\0' ' ' <"/proc/$pid/cmdline" 2>/dev/null | grep -qF "$dir/"
}

stop() {
  if alive slurmctld; then
    # Running jobs' slurmstepd would outlive slurmd: cancel them while the controller still answers.
    timeout 10 scancel --full --quiet --user="$(id -un)" 2>/dev/null || true
    for _ in $(seq 20); do
      [ -z "$(timeout 5 squeue --noheader --states=RUNNING,COMPLETING 2>/dev/null)" ] && break
      sleep 0.5
    done
  fi
  for daemon in "${daemons[@]}"; do
    alive "$daemon" || continue
    local pid
    pid=$(pid_of "$daemon")
    kill -TERM "$pid"
    for _ in $(seq 50); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.2
    done
    if kill -0 "$pid" 2>/dev/null; then
      echo "slurm-local: $daemon ($pid) ignored SIGTERM for 10 s; killing it" >&2
      kill -KILL "$pid" 2>/dev/null || true
    fi
  done
  rm -f "$dir"/run/*.pid
}

status() {
  local all=0
  for daemon in munged slurmctld slurmd; do
    if alive "$daemon"; then
      echo "$daemon: running (pid $(pid_of "$daemon"))"
    else
      echo "$daemon: not running"
      all=3
    fi
  done
  if [ $all -eq 0 ]; then
    echo "SLURM_CONF=$conf"
    timeout 10 sinfo --noheader --Node --format="node %N: %T, %c cpus" || all=3
  fi
  return $all
}

# Dies with the last lines of every log, after stopping what did start.
fail() {
  echo "slurm-local: $1" >&2
  for log in "$dir"/log/*.log; do
    [ -f "$log" ] && { echo "--- $log" >&2; tail -n 15 "$log" >&2; }
  done
  stop
  exit 1
}

free_port() {
  /usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

start() {
  [ "$(id -u)" -eq 0 ] || {
    echo "slurm-local: must run as root (slurmd starts each job as the user who submitted it); this is uid $(id -u)" >&2
    exit 1
  }
  local missing=()
  for tool in munged slurmctld slurmd sbatch squeue sinfo scancel scontrol; do
    command -v "$tool" >/dev/null || missing+=("$tool")
  done
  [ ${#missing[@]} -eq 0 ] || {
    echo "slurm-local: not installed: ${missing[*]} (Debian packages slurm-wlm and munge: bash scripts/install-deps.sh)" >&2
    exit 1
  }
  if [ -n "$(ls -A "$dir" 2>/dev/null)" ] && ! grep -qs '^# Written by scripts/slurm-local.sh' "$conf"; then
    echo "slurm-local: $dir holds files that are not an earlier cluster's; give an empty or new DIR" >&2
    exit 2
  fi
  stop  # whatever an earlier start in this DIR left running
  rm -rf "$dir"/{munge,run,log,ctld,spool} "$conf"
  mkdir -p "$dir"/{munge,run,log,ctld,spool}
  chmod 0711 "$dir" "$dir/munge"  # the socket's directory must let every user reach it; the key is 0400

  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
  chmod 0400 "$dir/munge/munge.key"
  munged --force --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" \
    --pid-file="$dir/run/munged.pid" --log-file="$dir/log/munged.log" --seed-file="$dir/munge/munged.seed" ||
    fail "munged did not start"

  # What slurmd detects (so the node is not drained for a smaller count), under this host's name.
  local host node
  host=$(hostname -s)
  node=$(slurmd -C | head -n 1 | sed -E "s/^NodeName=[^ ]+/NodeName=$host/; s/ RealMemory=[0-9]+//")
  cat >"$conf" <<EOF
# Written by scripts/slurm-local.sh start: one node, $host, with every core.
ClusterName=ccpilot-local
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
MailProg=/bin/true
SwitchType=switch/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
StateSaveLocation=$dir/ctld
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldTimeout=30
SlurmdTimeout=30
MinJobAge=600
$node NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF

  slurmctld -f "$conf" || fail "slurmctld did not start"
  slurmd -f "$conf" -N "$host" || fail "slurmd did not start"
  for _ in $(seq 60); do
    if [ "$(timeout 5 sinfo --noheader --Node --format=%T 2>/dev/null)" = idle ]; then
      echo "slurm-local: one-node cluster up in $dir"
      echo "export SLURM_CONF=$conf"
      return 0
    fi
    sleep 0.5
  done
  fail "the node did not become idle within 30 s (sinfo: $(timeout 5 sinfo --noheader --Node 2>&1 || true))"
}

case $command in
  start) start ;;
  stop) stop ;;
  status) status ;;
  *) usage ;;
esac
