#!/usr/bin/env bash
# Brings up a real one-node Slurm cluster (slurm-wlm + munge, with the
# slurm.conf written below), generates a dataset as a 4-task job array with the
# shipped examples/slurm/dataset_array.sbatch plus a dependent merge job, and requires the
# result to equal a one-process run byte for byte. Every daemon it starts is stopped by PID.
# Fails (never skips) when Slurm cannot come up.
#   slurm_array_test.sh KINSIM_BINARY SOURCE_DIR
set -euo pipefail
kinsim=$(realpath "$1")
src=$(realpath "$2")
spec=$src/tests/dataset/slurm-spec.yaml
shards=4

fail() { echo "slurm_array_test: $*" >&2; exit 1; }

for tool in munged munge unmunge slurmctld slurmd sbatch squeue scontrol sinfo setpriv; do
  command -v "$tool" >/dev/null || fail "$tool not found: install slurm-wlm and munge (./build.sh does)"
done
[ "$(id -u)" -eq 0 ] || fail "needs root (munged runs as the munge user, slurmd as root)"
[ -r /etc/munge/munge.key ] || fail "/etc/munge/munge.key missing (the munge package creates it)"

tmp=$(mktemp -d /tmp/kinsim-slurm.XXXXXX)
pids=()
cleanup() {
  local status=$?
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do kill "${pids[i]}" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  if [ $status -ne 0 ]; then
    for log in "$tmp"/munged.out "$tmp"/slurmctld.log "$tmp"/slurmd.log; do
      [ -f "$log" ] && { echo "--- $log" >&2; tail -n 20 "$log" >&2; }
    done
  fi
  rm -rf "$tmp"
}
trap cleanup EXIT

wait_for() {  # wait_for SECONDS DESCRIPTION COMMAND...
  local deadline=$((SECONDS + $1)) what=$2
  shift 2
  until "$@" >/dev/null 2>&1; do
    [ $SECONDS -lt $deadline ] || fail "timed out waiting for $what"
    sleep 0.2
  done
}

# munge (unless one already answers on this machine).
if ! (munge -n | unmunge) >/dev/null 2>&1; then
  mkdir -p /run/munge && chown munge:munge /run/munge
  setpriv --reuid=munge --regid=munge --init-groups "$(command -v munged)" -F \
    >"$tmp/munged.out" 2>&1 &
  pids+=($!)
  wait_for 15 munged bash -c 'munge -n | unmunge'
fi

# slurm.conf for this one node.
mkdir -p "$tmp/state" "$tmp/spool"
node=$(slurmd -C | head -n 1 | sed 's/^NodeName=[^ ]*/NodeName=localhost NodeAddr=127.0.0.1/')
export SLURM_CONF=$tmp/slurm.conf
cat >"$SLURM_CONF" <<CONF
ClusterName=ci
SlurmctldHost=localhost
SlurmUser=root
AuthType=auth/munge
CredType=cred/munge
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SwitchType=switch/none
ReturnToService=2
MailProg=/bin/true
SchedulerType=sched/backfill
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MaxArraySize=100001
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
$node State=UNKNOWN
PartitionName=ci Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF

slurmctld -D -f "$SLURM_CONF" >"$tmp/slurmctld.out" 2>&1 &
pids+=($!)
wait_for 30 "slurmctld (scontrol ping)" bash -c 'scontrol ping | grep -q UP'
slurmd -D -f "$SLURM_CONF" -N localhost >"$tmp/slurmd.out" 2>&1 &
pids+=($!)
wait_for 30 "slurmd (node idle)" bash -c 'sinfo -h -o %T | grep -q idle'

# The reference: one process.
"$kinsim" dataset "$spec" --out "$tmp/single" --threads 1 >/dev/null

# The array and the merge that waits for it, as the README shows.
jid=$(sbatch --parsable --array=0-$((shards - 1)) --cpus-per-task=1 --chdir="$tmp" \
  --output="$tmp/%A_%a.out" --export=ALL,KINSIM="$kinsim" \
  "$src/examples/slurm/dataset_array.sbatch" "$spec" "$tmp/sharded")
mid=$(sbatch --parsable --dependency=afterok:"$jid" --chdir="$tmp" --output="$tmp/merge.out" \
  --wrap "'$kinsim' dataset --merge '$tmp/sharded'")
deadline=$((SECONDS + 240))
while [ -n "$(squeue -h -j "$jid,$mid" 2>/dev/null)" ]; do
  [ $SECONDS -lt $deadline ] || fail "jobs $jid and $mid did not finish"
  sleep 0.5
done

for ((i = 0; i < shards; i++)); do
  grep -q "(shard $i of $shards)" "$tmp/${jid}_$i.out" ||
    fail "array task $i did not finish: $(cat "$tmp/${jid}_$i.out" 2>/dev/null)"
done
grep -q "merged the shard manifests" "$tmp/merge.out" || fail "merge job: $(cat "$tmp/merge.out")"
diff -r "$tmp/single" "$tmp/sharded" >&2 || fail "the array's dataset differs from the one-process run"
"$kinsim" dataset --verify "$tmp/sharded" >/dev/null || fail "--verify failed on the array's dataset"
files=$(find "$tmp/sharded" -type f | wc -l)
echo "slurm array: $shards shards on a one-node cluster, $files files identical to the one-process run"
