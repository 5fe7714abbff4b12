#!/usr/bin/env bash
# One shard of a generated dataset, as a task of a Slurm job array (submit-dataset.sh submits
# it): task i makes shard i+1 of SHARDS (every SHARDS-th object) with --jobs set to the task's
# CPUs into OUT/shard-K-of-N, resuming what an earlier attempt left there.
# Environment: ORANGESIM, OUT, SHARDS, GENERATE_ARGS (the dataset generate options, one string).
#SBATCH --job-name=orangesim-dataset
set -euo pipefail
: "${ORANGESIM:?} ${OUT:?} ${SHARDS:?} ${SLURM_ARRAY_TASK_ID:?}"
k=$((SLURM_ARRAY_TASK_ID + 1))
jobs="${SLURM_CPUS_PER_TASK:-1}"
echo "dataset.sbatch: shard $k/$SHARDS with $jobs processes on $(hostname): ${GENERATE_ARGS:-}"
# shellcheck disable=SC2086  # GENERATE_ARGS is a list of options
exec "$ORANGESIM" dataset generate --out "$OUT/shard-$k-of-$SHARDS" --shard "$k/$SHARDS" \
  --jobs "$jobs" --resume --no-progress ${GENERATE_ARGS:-}
