#!/usr/bin/env bash
# A single-node SLURM cluster on this machine, from Debian's slurm-wlm and munge, for the tests and for a
# workstation: munged, slurmctld and slurmd as root, everything (key, configuration, state, spool, logs,
# sockets, pid files) in one directory, on their own ports, with no cgroups (proctrack/linuxproc,
# task/none). Clients find it through SLURM_CONF=DIR/slurm.conf.
#   setup/local_slurm.sh start DIR    start it (waits until the node is idle), prints export SLURM_CONF=...
#   setup/local_slurm.sh stop DIR     stop the daemons it started, by their pid files
# Ports: SLURM_LOCAL_PORT (default 16817) and the next one.
set -euo pipefail
cmd=${1:-} dir=${2:-}
[ -n "$cmd" ] && [ -n "$dir" ] || { echo "usage: $0 start|stop DIR" >&2; exit 2; }
mkdir -p "$dir" && dir=$(cd "$dir" && pwd)
conf=$dir/slurm.conf

stop() {
  local name pid
  for name in slurmd slurmctld munged; do
    [ -f "$dir/$name.pid" ] || continue
    pid=$(cat "$dir/$name.pid")
    if kill -0 "$pid" 2>/dev/null; then
      kill "$pid"
      for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -0 "$pid" 2>/dev/null && kill -9 "$pid"
    fi
    rm -f "$dir/$name.pid"
  done
}

if [ "$cmd" = stop ]; then stop; exit 0; fi
[ "$cmd" = start ] || { echo "usage: $0 start|stop DIR" >&2; exit 2; }
[ "$(id -u)" = 0 ] || { echo "$0: the daemons run as root (slurmd must start jobs as their user)" >&2; exit 1; }
for exe in munged slurmctld slurmd sbatch sinfo; do
  command -v "$exe" > /dev/null || { echo "$0: $exe missing: run 'make cluster-deps'" >&2; exit 1; }
done
port=${SLURM_LOCAL_PORT:-16817}
mkdir -p "$dir/state" "$dir/spool" "$dir/munge"
chmod 700 "$dir/munge"
[ -f "$dir/munge/munge.key" ] || { dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none; chmod 400 "$dir/munge/munge.key"; }
cpus=$(nproc)
mem=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 - 1024 ))
cat > "$conf" <<EOF
ClusterName=cohesive
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
SchedulerType=sched/backfill
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
SlurmdTimeout=60
MinJobAge=600
NodeName=local1 NodeHostname=$(hostname) NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=local Nodes=local1 Default=YES MaxTime=INFINITE State=UP
EOF
stop  # daemons of an earlier start in this directory
munged --force --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" --pid-file="$dir/munged.pid" \
  --log-file="$dir/munged.log" --seed-file="$dir/munge/munge.seed"
export SLURM_CONF=$conf
slurmctld -f "$conf"
slurmd -f "$conf" -N local1
for _ in $(seq 300); do
  state=$(sinfo -h -n local1 -o %T 2>/dev/null || true)
  case $state in idle*|mixed*|allocated*) echo "export SLURM_CONF=$conf"; exit 0;; esac
  sleep 0.2
done
echo "$0: the node did not come up (state '${state:-none}'); see $dir/slurmctld.log, $dir/slurmd.log" >&2
stop
exit 1
