#!/usr/bin/env bash
# After every shard of a dataset's job array succeeded (afterok): joins them into OUT/merged,
# which fails on an image missing or made twice.
# Environment: ORANGESIM, OUT, SHARDS.
#SBATCH --job-name=orangesim-dataset-merge
set -euo pipefail
: "${ORANGESIM:?} ${OUT:?} ${SHARDS:?}"
shards=()
for k in $(seq 1 "$SHARDS"); do shards+=("$OUT/shard-$k-of-$SHARDS"); done
exec "$ORANGESIM" dataset merge "${shards[@]}" --out "$OUT/merged" --overwrite
