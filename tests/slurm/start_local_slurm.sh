#!/usr/bin/env bash
# Starts a one-node Slurm on this machine for tests: munged, slurmctld and slurmd, all
# under DIR (a new temporary folder when none is given), on free loopback ports, with
# one node sized from this machine (its cores and 90% of its memory). Prints
#   SLURM_CONF=DIR/slurm.conf
# on stdout when the node is up; point sbatch/squeue at it with that variable.
# Stop it with tests/slurm/stop_local_slurm.sh DIR.
# Exits 77 (ctest's skip code here) with the reason on stderr when Slurm cannot start
# here: not root, a daemon or client missing, or the node never comes up.
set -uo pipefail
skip() { echo "start_local_slurm: cannot start Slurm: $*" >&2; exit 77; }
[ "$(id -u)" = 0 ] || skip "not root (munged, slurmctld and slurmd are started as root here)"
for p in munged mungekey slurmctld slurmd sbatch squeue sinfo scontrol python3; do
  command -v "$p" >/dev/null 2>&1 || [ -x "/usr/sbin/$p" ] || skip "'$p' is not installed (apt-get install slurm-wlm munge)"
done
export PATH="$PATH:/usr/sbin"
DIR="${1:-$(mktemp -d /tmp/fracture-slurm.XXXXXX)}"
mkdir -p "$DIR"/{state,spool,log} && DIR="$(cd "$DIR" && pwd)"
chmod 700 "$DIR"

# Two free TCP ports on loopback (bound and released by the kernel's choice).
read -r CTLD_PORT SLURMD_PORT < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')

# munge: its own key, socket and files, so nothing of the system's is used or changed.
mungekey --create --keyfile="$DIR/munge.key" --force >/dev/null 2>&1 || \
  dd if=/dev/urandom of="$DIR/munge.key" bs=1024 count=1 status=none
chmod 400 "$DIR/munge.key"
munged --force --socket="$DIR/munge.socket" --key-file="$DIR/munge.key" --pid-file="$DIR/munged.pid" \
  --log-file="$DIR/log/munged.log" --seed-file="$DIR/munged.seed" 2>"$DIR/log/munged.err" ||
  skip "munged did not start: $(tail -n 3 "$DIR/log/munged.err" "$DIR/log/munged.log" 2>/dev/null | tr '\n' ' ')"

CPUS=$(nproc)
MEM_MB=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) * 9 / 10 / 1024 ))
HOST=$(hostname -s)
cat >"$DIR/slurm.conf" <<CONF
# Written by tests/slurm/start_local_slurm.sh: a one-node test cluster on loopback.
ClusterName=fracture-test
SlurmctldHost=$HOST(127.0.0.1)
SlurmctldPort=$CTLD_PORT
SlurmdPort=$SLURMD_PORT
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$DIR/munge.socket
CredType=cred/munge
StateSaveLocation=$DIR/state
SlurmdSpoolDir=$DIR/spool
SlurmctldPidFile=$DIR/slurmctld.pid
SlurmdPidFile=$DIR/slurmd.pid
SlurmctldLogFile=$DIR/log/slurmctld.log
SlurmdLogFile=$DIR/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
KillWait=5
MinJobAge=60
MaxArraySize=1001
NodeName=localnode NodeAddr=127.0.0.1 NodeHostname=$HOST CPUs=$CPUS RealMemory=$MEM_MB State=UNKNOWN
PartitionName=debug Nodes=localnode Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$DIR/slurm.conf"
slurmctld -i -f "$SLURM_CONF" 2>"$DIR/log/slurmctld.err" ||
  { "$(dirname "$0")/stop_local_slurm.sh" "$DIR"; skip "slurmctld did not start: $(tail -n 3 "$DIR/log/slurmctld.log" "$DIR/log/slurmctld.err" 2>/dev/null | tr '\n' ' ')"; }
slurmd -N localnode -f "$SLURM_CONF" 2>"$DIR/log/slurmd.err" ||
  { "$(dirname "$0")/stop_local_slurm.sh" "$DIR"; skip "slurmd did not start: $(tail -n 3 "$DIR/log/slurmd.log" "$DIR/log/slurmd.err" 2>/dev/null | tr '\n' ' ')"; }
# Up when the node is idle (at most 30 s: slurmd registers within a second or two).
for _ in $(seq 60); do
  state=$(sinfo -h -N -o %t 2>/dev/null | head -n 1)
  [ "$state" = idle ] && { echo "SLURM_CONF=$SLURM_CONF"; exit 0; }
  sleep 0.5
done
"$(dirname "$0")/stop_local_slurm.sh" "$DIR"
skip "the node did not become idle in 30 s (state '${state:-none}'); slurmd log: $(tail -n 3 "$DIR/log/slurmd.log" 2>/dev/null | tr '\n' ' ')"
