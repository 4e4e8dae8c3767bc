#!/bin/bash
# A kinsim dataset as a Slurm job array: array task I renders shard I of N, and a job that
# depends on the array joins the shards' manifests. With N tasks:
#
#   jid=$(sbatch --parsable --array=0-$((N-1)) examples/slurm/dataset_array.sbatch SPEC.yaml OUT)
#   sbatch --dependency=afterok:$jid --wrap "kinsim dataset --merge OUT"
#   # later, anywhere: kinsim dataset --verify OUT
#
# OUT must be on a file system every node sees. A task that dies can simply be run again:
# it keeps the samples its shard already wrote (checked by SHA-256) and renders the rest.
# KINSIM names the binary when it is not on PATH.
#SBATCH --job-name=kinsim-dataset
#SBATCH --cpus-per-task=2
#SBATCH --output=kinsim-dataset-%A_%a.out
set -euo pipefail
spec=$1
out=$2
shard=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-0}))
exec "${KINSIM:-kinsim}" dataset "$spec" --out "$out" \
  --shard "$shard" --num-shards "$SLURM_ARRAY_TASK_COUNT" \
  --threads "${SLURM_CPUS_PER_TASK:-1}"
