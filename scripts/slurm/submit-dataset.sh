#!/usr/bin/env bash
# Submits `dataset generate` to Slurm: a job array of N shards (dataset.sbatch: every Nth object
# each) and a merge job that runs after all of them succeeded (dataset-merge.sbatch, afterok).
# Usage: scripts/slurm/submit-dataset.sh OUT N [--cpus C] [--binary PATH] [--partition P]
#                                         -- GENERATE_OPTIONS...
# e.g. submit-dataset.sh /shared/jacquard_sim 64 --cpus 4 -- --images 54000 --views 4 --seed 1
# Prints the two job ids ("array ID", "merge ID"); the set lands in OUT/merged.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
# shellcheck source=scripts/slurm/submit-lib.sh
source "$here/submit-lib.sh"
[ $# -ge 2 ] || { sed -n '2,8p' "$0" >&2; exit 2; }
out="$(realpath -m "$1")"
shards="$2"
shift 2
require_shards submit-dataset.sh "$shards"
cpus=2
binary="$root/build/orangesim"
partition=()
generate=()
while [ $# -gt 0 ]; do
  case "$1" in
    --cpus) cpus="$2"; shift 2 ;;
    --binary) binary="$(realpath "$2")"; shift 2 ;;
    --partition) partition=(--partition "$2"); shift 2 ;;
    --) shift; generate=("$@"); break ;;
    *) echo "submit-dataset.sh: unknown option '$1' (dataset generate's options go after --)" >&2; exit 2 ;;
  esac
done
require_binary submit-dataset.sh "$binary"
for a in "${generate[@]}"; do
  case "$a" in
    --out|--shard|--jobs|--resume) echo "submit-dataset.sh: $a is set per shard; leave it out" >&2; exit 2 ;;
    *\ *) echo "submit-dataset.sh: option '$a' holds a space; not supported" >&2; exit 2 ;;
  esac
done
export ORANGESIM="$binary" OUT="$out" SHARDS="$shards" GENERATE_ARGS="${generate[*]}"
export ORANGESIM_ROOT="${ORANGESIM_ROOT:-$root}"
submit_array_then_merge "$here/dataset.sbatch" "$here/dataset-merge.sbatch"
echo "submit-dataset.sh: $shards shards into $out (merged: $out/merged)" >&2
