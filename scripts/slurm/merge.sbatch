#!/usr/bin/env bash
# After every shard of a sweep's job array succeeded (afterok): joins them into OUT/merged (which
# fails on a trial missing or run twice) and writes its report and plots.
# Environment: ORANGESIM, OUT, SHARDS (as sweep.sbatch).
#SBATCH --job-name=orangesim-sweep-merge
set -euo pipefail
: "${ORANGESIM:?} ${OUT:?} ${SHARDS:?}"
shards=()
for k in $(seq 1 "$SHARDS"); do shards+=("$OUT/shard-$k-of-$SHARDS"); done
"$ORANGESIM" sweep merge "${shards[@]}" --out "$OUT/merged"
"$ORANGESIM" sweep report "$OUT/merged" ${NO_PLOTS:+--no-plots}
