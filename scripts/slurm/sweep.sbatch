#!/usr/bin/env bash
# One shard of a sweep, as a task of a Slurm job array (scripts/slurm/submit-sweep.sh submits it):
# task i runs shard i+1 of SHARDS with --jobs set to the task's CPUs, into OUT/shard-K-of-N, and
# resumes whatever an earlier attempt of the same task left there.
# Environment (submit-sweep.sh exports it): ORANGESIM (the binary), SWEEP (the sweep file), OUT,
# SHARDS, and ORANGESIM_ROOT when the project is not where the binary was built.
#SBATCH --job-name=orangesim-sweep
set -euo pipefail
: "${ORANGESIM:?} ${SWEEP:?} ${OUT:?} ${SHARDS:?} ${SLURM_ARRAY_TASK_ID:?}"
k=$((SLURM_ARRAY_TASK_ID + 1))
jobs="${SLURM_CPUS_PER_TASK:-1}"
echo "sweep.sbatch: shard $k/$SHARDS of $SWEEP with $jobs processes on $(hostname)"
exec "$ORANGESIM" sweep "$SWEEP" --shard "$k/$SHARDS" --jobs "$jobs" \
  --out "$OUT/shard-$k-of-$SHARDS" --resume
