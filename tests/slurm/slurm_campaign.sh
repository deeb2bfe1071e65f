#!/usr/bin/env bash
# A gur certify campaign through Slurm, on this machine: starts munged,
# slurmctld and slurmd in a scratch directory (Debian's slurm-wlm and
# munge; no system file is read or written, no cgroup is needed), submits
# a 4-shard campaign with scripts/certify-slurm.sh --wait, checks that the
# merged report equals a one-process run's but for the timing and the shard
# bookkeeping, and stops the daemons (by their PIDs) however it ends.
#
#   slurm_campaign.sh GUR SOURCE_DIR WORK_DIR
#
# Exit 0: the same report; 1: not (or the cluster did not work); 77 (CTest's
# SKIP_RETURN_CODE): the Slurm or munge programs are not installed.
set -euo pipefail
gur=$1
src=$2
work=$3

for p in munged slurmctld slurmd sbatch sinfo scontrol scancel; do
  if ! command -v "$p" >/dev/null && [[ ! -x /usr/sbin/$p ]]; then
    echo "slurm_campaign.sh: $p is not installed (Debian: apt-get install slurm-wlm munge); skipped"
    exit 77
  fi
done
PATH=$PATH:/usr/sbin

rm -rf "$work"
mkdir -p "$work"
S=$(mktemp -d "$work/cluster.XXXXXX")
mkdir -p "$S"/{state,spool,log,munge}
pids=()
user=$(id -un)
cleanup() {
  local status=$?
  # The jobs first (their slurmstepd go with them), then the daemons, each
  # by the PID it was started with.
  # Only ever this scratch cluster's jobs, never those of a real cluster the
  # machine may belong to.
  if [[ ${SLURM_CONF:-} == "$S/slurm.conf" ]]; then
    scancel --quiet --user="$user" >/dev/null 2>&1 || true
  fi
  for ((i = ${#pids[@]} - 1; i >= 0; --i)); do kill "${pids[i]}" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  if ((status != 0 && status != 77)); then
    for f in "$S"/log/*.log "$S"/munge/munged.log "$work"/campaign/logs/*.log; do
      [[ -f $f ]] && { echo "--- $f"; tail -n 30 "$f"; }
    done
  fi
  exit "$status"
}
trap cleanup EXIT
# A signal (CTest's timeout) exits through the EXIT trap too.
trap 'exit 143' TERM
trap 'exit 130' INT
trap 'exit 129' HUP

host=$(hostname -s)
# Two free TCP ports (the kernel's choice, released just before use).
read -r ctld_port d_port < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')

head -c 1024 /dev/urandom >"$S/munge.key"
chmod 400 "$S/munge.key"
chmod 700 "$S/munge"
munged --foreground --force --key-file="$S/munge.key" --socket="$S/munge/munge.socket" \
  --pid-file="$S/munge/munged.pid" --log-file="$S/munge/munged.log" \
  --seed-file="$S/munge/munged.seed" &
pids+=($!)
for _ in $(seq 50); do [[ -S $S/munge/munge.socket ]] && break; sleep 0.1; done
[[ -S $S/munge/munge.socket ]] || { echo "slurm_campaign.sh: munged did not start"; exit 1; }

cat >"$S/slurm.conf" <<CONF
ClusterName=gurtest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
AuthInfo=socket=$S/munge/munge.socket
CredType=cred/munge
SlurmctldPort=$ctld_port
SlurmdPort=$d_port
StateSaveLocation=$S/state
SlurmdSpoolDir=$S/spool
SlurmctldPidFile=$S/slurmctld.pid
SlurmdPidFile=$S/slurmd.pid
SlurmctldLogFile=$S/log/slurmctld.log
SlurmdLogFile=$S/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SlurmdParameters=config_overrides
MpiDefault=none
ReturnToService=2
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc)
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$S/slurm.conf
slurmctld -D -i -f "$SLURM_CONF" >"$S/log/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" >"$S/log/slurmd.out" 2>&1 &
pids+=($!)
state=
for _ in $(seq 150); do
  state=$(sinfo -h -N -o %T 2>/dev/null || true)
  [[ $state == idle ]] && break
  sleep 0.2
done
[[ $state == idle ]] || { echo "slurm_campaign.sh: the node is '$state', not idle, after 30 s"; exit 1; }
echo "slurm_campaign.sh: a one-node cluster on $host (ports $ctld_port, $d_port) is up"

args=(--cases 60 --seed 9)
extra=(--slices 5 --partitions 0 --bits 128)
timeout 120 bash "$src/scripts/certify-slurm.sh" "${args[@]}" --shards 4 --gur "$gur" \
  --out "$work/campaign" --wait -- "${extra[@]}"
"$gur" certify "${args[@]}" "${extra[@]}" --jobs 1 --quiet --report "$work/one.json" \
  --out "$work/one-failures" >"$work/one.txt"
python3 "$src/tests/cli/same_report.py" --ignore-shards "$work/one.json" "$work/campaign/report.json"
grep -q "shards 0,1,2,3 of 4, 60 run" "$work/campaign/report.txt"
for k in 0 1 2 3; do
  grep -q "certify: shard $k/4 (SLURM_ARRAY_TASK_ID=$k of 0-3)" "$work/campaign/logs/shard-$k.log"
done
echo "slurm_campaign.sh: the merged report of 4 Slurm array tasks is the one-process run's"
