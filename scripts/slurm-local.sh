#!/usr/bin/env bash
# A single-node SLURM on this machine for testing the study workflow's cluster path
# (docs/study.md "On a SLURM cluster"): munged, slurmctld and slurmd from Debian's packages
# (scripts/install-deps.sh --cluster), everything they write inside DIR.
#   scripts/slurm-local.sh start DIR   write DIR/slurm.conf, start the three daemons, wait
#   scripts/slurm-local.sh wait DIR    wait until the node is idle (default 60 s, SLURM_LOCAL_WAIT)
#   scripts/slurm-local.sh stop DIR    cancel every job, stop the daemons
#   scripts/slurm-local.sh env DIR     print the export line: eval "$(scripts/slurm-local.sh env DIR)"
# The node is this host (`hostname -s`) with all its cores (or SLURM_LOCAL_CPUS) and memory,
# partition `compute`; proctrack/linuxproc and task/none (no cgroups: containers seldom allow
# them), no accounting (no slurmdbd: job states come from squeue/scontrol). Ports:
# SLURM_LOCAL_PORT (slurmctld) and the next one (slurmd); default 16817. Exits non-zero with
# the daemon's log when one refuses.
set -euo pipefail
usage() { sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
[ $# -eq 2 ] || usage
cmd=$1
mkdir -p "$2"
dir=$(cd "$2" && pwd)
conf=$dir/slurm.conf
node=$(hostname -s)
export SLURM_CONF=$conf

fail() { echo "slurm-local: error: $*" >&2; exit 1; }

pid_alive() { [ -f "$1" ] && kill -0 "$(cat "$1")" 2>/dev/null; }

write_conf() {
  local port=${SLURM_LOCAL_PORT:-16817} cpus mem overrides=""
  # SLURM_LOCAL_CPUS: declare more CPUs than the machine has (tests that hold a sleeping job
  # beside an MPI job); slurmd then takes the node's figures from slurm.conf
  cpus=${SLURM_LOCAL_CPUS:-$(nproc)}
  [ "$cpus" -gt "$(nproc)" ] && overrides="SlurmdParameters=config_overrides"
  # leave 1 GB to the system; slurmd refuses a node that claims more than it has
  mem=$(( $(awk '/^MemTotal:/ {print int($2 / 1024)}' /proc/meminfo) - 1024 ))
  cat > "$conf" <<EOF
# written by scripts/slurm-local.sh: a single-node SLURM for tests
ClusterName=erodem-local
SlurmctldHost=$node
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=$(id -un)
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/run/munge.socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
SchedulerType=sched/backfill
ReturnToService=2
# finished jobs stay visible to scontrol for an hour (the workflow's status script and the
# tests ask it; there is no accounting database)
MinJobAge=3600
# a cancelled or timed-out job's processes get SIGTERM, then SIGKILL after 5 s
KillWait=5
$overrides
NodeName=$node CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=compute Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
}

wait_idle() {
  local limit=${SLURM_LOCAL_WAIT:-60} t=0 state=""
  while [ "$t" -lt "$limit" ]; do
    state=$(sinfo -h -n "$node" -o %T 2>/dev/null || true)
    [ "$state" = idle ] && { echo "slurm-local: node $node idle"; return 0; }
    sleep 1; t=$((t + 1))
  done
  echo "slurm-local: error: node $node not idle after $limit s (state '${state:-no answer}')" >&2
  tail -n 20 "$dir/log/slurmctld.log" "$dir/log/slurmd.log" >&2 2>/dev/null || true
  return 1
}

start() {
  command -v slurmctld >/dev/null && command -v slurmd >/dev/null && command -v munged >/dev/null \
    || fail "slurmctld, slurmd or munged missing: run scripts/install-deps.sh --cluster"
  pid_alive "$dir/run/slurmctld.pid" && fail "already running in $dir (stop it first)"
  rm -rf "$dir/state" "$dir/spool" "$dir/log" "$dir/run" "$dir/munge"
  mkdir -p "$dir/state" "$dir/spool" "$dir/log" "$dir/run" "$dir/munge"
  # munged checks permissions: its key private, the socket's directory open to all
  chmod 700 "$dir/munge"; chmod 755 "$dir/run" "$dir"
  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
  chmod 400 "$dir/munge/munge.key"
  munged --key-file="$dir/munge/munge.key" --socket="$dir/run/munge.socket" \
    --pid-file="$dir/run/munged.pid" --log-file="$dir/munge/munged.log" \
    --seed-file="$dir/munge/munged.seed" \
    || { cat "$dir/munge/munged.log" >&2; fail "munged refused to start"; }
  write_conf
  slurmctld -f "$conf" || { tail -n 20 "$dir/log/slurmctld.log" >&2; fail "slurmctld refused to start"; }
  slurmd -f "$conf" || { tail -n 20 "$dir/log/slurmd.log" >&2; fail "slurmd refused to start"; }
  wait_idle
}

stop() {
  [ -f "$conf" ] && scancel --full --quiet --partition=compute 2>/dev/null || true
  local p
  for p in slurmd slurmctld munged; do
    if pid_alive "$dir/run/$p.pid"; then
      kill "$(cat "$dir/run/$p.pid")"
      for _ in $(seq 1 20); do pid_alive "$dir/run/$p.pid" || break; sleep 0.5; done
    fi
  done
  echo "slurm-local: stopped ($dir)"
}

case "$cmd" in
  start) start ;;
  wait) wait_idle ;;
  stop) stop ;;
  env) echo "export SLURM_CONF=$conf" ;;
  *) usage ;;
esac
