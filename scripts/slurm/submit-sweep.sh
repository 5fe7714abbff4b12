#!/usr/bin/env bash
# Submits a sweep to Slurm: a job array of N shards (sweep.sbatch, one shard a task) and a merge
# + report job that runs after all of them succeeded (merge.sbatch, --dependency=afterok).
# Usage: scripts/slurm/submit-sweep.sh SWEEP.yaml N [--out DIR] [--cpus C] [--binary PATH]
#                                       [--partition P] [--no-plots] [-- EXTRA_SBATCH_ARGS...]
# Prints the two job ids ("array ID" and "merge ID"); results land in DIR/merged (default
# results/sweeps/NAME, on a file system the nodes share).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
# shellcheck source=scripts/slurm/submit-lib.sh
source "$here/submit-lib.sh"
[ $# -ge 2 ] || { sed -n '2,7p' "$0" >&2; exit 2; }
sweep="$(realpath "$1")"
shards="$2"
shift 2
require_shards submit-sweep.sh "$shards"
[ -f "$sweep" ] || { echo "submit-sweep.sh: no sweep file $sweep" >&2; exit 2; }
name="$(sed -n 's/^name: *\([A-Za-z0-9_.-]*\).*/\1/p' "$sweep" | head -1)"
out="$root/results/sweeps/${name:-$(basename "$sweep" .yaml)}"
cpus=2
binary="$root/build/orangesim"
partition=()
no_plots=""
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="$(realpath -m "$2")"; shift 2 ;;
    --cpus) cpus="$2"; shift 2 ;;
    --binary) binary="$(realpath "$2")"; shift 2 ;;
    --partition) partition=(--partition "$2"); shift 2 ;;
    --no-plots) no_plots=1; shift ;;
    --) shift; extra=("$@"); break ;;
    *) echo "submit-sweep.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done
require_binary submit-sweep.sh "$binary"
export ORANGESIM="$binary" SWEEP="$sweep" OUT="$out" SHARDS="$shards" NO_PLOTS="$no_plots"
export ORANGESIM_ROOT="${ORANGESIM_ROOT:-$root}"
submit_array_then_merge "$here/sweep.sbatch" "$here/merge.sbatch" "${extra[@]}"
echo "submit-sweep.sh: $shards shards of $sweep into $out (merged: $out/merged)" >&2
