#!/usr/bin/env bash
# A private single-node Slurm cluster for tests/slurm_array.rs:
#   cluster.sh start DIR   starts munged, slurmctld and slurmd with every
#                          file (key, sockets, state, logs, slurm.conf) in DIR
#                          and waits until the node is idle; prints the
#                          SLURM_CONF to use.
#   cluster.sh stop DIR    stops those daemons (by their pid files).
# Exit status 77 from start means "cannot run here" (binaries missing or a
# daemon did not come up); the reason is on stderr and in DIR/log/.
# Needs Debian's slurm-wlm and munge (.ci/run installs them) and root, as
# slurmd must start jobs as their user.
set -uo pipefail
# the daemons live in sbin, which a clean environment's PATH may lack
export PATH="$PATH:/usr/sbin:/sbin"

cmd=${1:-}
dir=${2:-}
if [[ -z "$cmd" || -z "$dir" ]]; then
    echo "usage: $0 start|stop DIR" >&2
    exit 2
fi
dir=$(mkdir -p "$dir" && cd "$dir" && pwd)

stop() {
    for pidfile in "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munge/munged.pid"; do
        [[ -f "$pidfile" ]] || continue
        pid=$(cat "$pidfile" 2>/dev/null)
        if [[ -n "$pid" ]] && kill -0 "$pid" 2>/dev/null; then
            kill "$pid" 2>/dev/null
            for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
            kill -9 "$pid" 2>/dev/null
        fi
        rm -f "$pidfile"
    done
}

cannot() {
    echo "slurm cluster not started: $*" >&2
    stop
    exit 77
}

if [[ "$cmd" == stop ]]; then
    stop
    exit 0
fi
[[ "$cmd" == start ]] || { echo "usage: $0 start|stop DIR" >&2; exit 2; }

for b in munged slurmctld slurmd sbatch sinfo squeue; do
    command -v "$b" >/dev/null || cannot "$b is not installed (apt-get install slurm-wlm munge)"
done
[[ $(id -u) == 0 ]] || cannot "slurmd must run as root to start jobs"

stop  # leftovers of an earlier run in the same folder
rm -rf "$dir/state" "$dir/spool" "$dir/log" "$dir/munge"
mkdir -p "$dir/state" "$dir/spool" "$dir/log" "$dir/munge"
chmod 700 "$dir/munge"

# munge: a fresh key and a private socket
head -c 1024 /dev/urandom > "$dir/munge/munge.key"
chmod 400 "$dir/munge/munge.key"
timeout 20 munged --force \
    --socket="$dir/munge/munge.sock" \
    --key-file="$dir/munge/munge.key" \
    --pid-file="$dir/munge/munged.pid" \
    --log-file="$dir/munge/munged.log" \
    --seed-file="$dir/munge/munged.seed" \
    || cannot "munged did not start: $(tail -3 "$dir/munge/munged.log" 2>/dev/null)"

host=$(hostname -s)
cpus=$(nproc)
# ports: a free pair above 20000, derived from the folder so that two test
# runs in different folders do not collide
base=$(( 20000 + $(printf '%s' "$dir" | cksum | cut -d' ' -f1) % 20000 * 2 ))
cat > "$dir/slurm.conf" <<CONF
ClusterName=fabricgen
SlurmctldHost=$host
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.sock
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$base
SlurmdPort=$(( base + 1 ))
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
KillWait=10
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$dir/slurm.conf"

timeout 30 slurmctld -f "$SLURM_CONF" || cannot "slurmctld did not start: $(tail -3 "$dir/log/slurmctld.log" 2>/dev/null)"
timeout 30 slurmd -f "$SLURM_CONF" || cannot "slurmd did not start: $(tail -3 "$dir/log/slurmd.log" 2>/dev/null)"

for _ in $(seq 120); do
    state=$(timeout 5 sinfo -h -o '%T' 2>/dev/null | head -1)
    if [[ "$state" == idle* ]]; then
        echo "$SLURM_CONF"
        exit 0
    fi
    sleep 0.5
done
cannot "the node did not become idle (state: ${state:-none}): $(tail -3 "$dir/log/slurmd.log" 2>/dev/null)"
