#!/bin/bash
# A one-node Slurm cluster on localhost for tests (docs/batch.md "Slurm", platform notes):
# munged on a private socket, slurmctld and slurmd with a configuration, state and ports of
# their own in DIR. Needs root and Debian's slurm-wlm and munge.
#   slurm_cluster.sh start DIR   starts the daemons, waits until the node is idle; prints
#                                "export SLURM_CONF=DIR/slurm.conf"; exit 77 if they cannot run
#   slurm_cluster.sh stop DIR    stops the daemons it started, by their pid files
set -u
cmd=${1:?usage: slurm_cluster.sh start|stop DIR}
dir=${2:?usage: slurm_cluster.sh start|stop DIR}
ctld_port=${SLURM_TEST_PORT:-16917}

skip() { echo "SKIP: Slurm test cluster: $*" >&2; exit 77; }

stop() {
  for d in slurmd slurmctld munged; do
    local pf="$dir/$d.pid"
    [ -f "$pf" ] || continue
    local pid
    pid=$(cat "$pf")
    if [ -n "$pid" ] && kill "$pid" 2>/dev/null; then
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -9 "$pid" 2>/dev/null || true
    fi
    rm -f "$pf"
  done
}

if [ "$cmd" = stop ]; then stop; exit 0; fi
[ "$cmd" = start ] || { echo "usage: slurm_cluster.sh start|stop DIR" >&2; exit 2; }

[ "$(id -u)" -eq 0 ] || skip "needs root (slurmd runs jobs as root here)"
for b in munged slurmctld slurmd sbatch squeue sinfo; do
  command -v "$b" >/dev/null || skip "'$b' not installed (packaging/install-deps.sh: slurm-wlm, munge)"
done

mkdir -p "$dir"/{state,spool,log}
dd if=/dev/urandom of="$dir/munge.key" bs=1024 count=1 status=none
chmod 400 "$dir/munge.key"
munged --force --key-file="$dir/munge.key" --socket="$dir/munge.socket" \
  --pid-file="$dir/munged.pid" --log-file="$dir/log/munged.log" --seed-file="$dir/munge.seed" \
  || skip "munged did not start (see $dir/log/munged.log)"

cat > "$dir/slurm.conf" <<CONF
ClusterName=teleoptest
SlurmctldHost=localhost
SlurmctldPort=$ctld_port
SlurmdPort=$((ctld_port + 1))
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge.socket
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
MinJobAge=600
NodeName=localhost CPUs=$(nproc) RealMemory=4000 State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$dir/slurm.conf"
slurmctld -f "$SLURM_CONF" || { stop; skip "slurmctld did not start (see $dir/log/slurmctld.log)"; }
slurmd -f "$SLURM_CONF" || { stop; skip "slurmd did not start (see $dir/log/slurmd.log)"; }
for _ in $(seq 60); do
  if sinfo -h -o %t 2>/dev/null | grep -qx idle; then
    echo "export SLURM_CONF=$SLURM_CONF"
    exit 0
  fi
  sleep 0.5
done
sinfo >&2 || true
tail -5 "$dir/log/slurmctld.log" "$dir/log/slurmd.log" >&2 || true
stop
skip "the node did not become idle within 30 s"
