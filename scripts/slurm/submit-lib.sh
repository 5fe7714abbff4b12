#!/usr/bin/env bash
# What submit-sweep.sh and submit-dataset.sh share, sourced by both: checks of their arguments
# and the submission of a job array of N shards followed by a merge job that runs after all of
# them succeeded (afterok; the merge is cancelled, not left pending, when a shard fails).

# require_shards TOOL N: N must be a positive whole number.
require_shards() {
  [[ "$2" =~ ^[1-9][0-9]*$ ]] || { echo "$1: N must be a positive number" >&2; exit 2; }
}

# require_binary TOOL PATH: the orangesim binary the nodes run must be there.
require_binary() {
  [ -x "$2" ] || { echo "$1: no orangesim binary at $2 (build it first)" >&2; exit 2; }
}

# submit_array_then_merge ARRAY.sbatch MERGE.sbatch [SBATCH_ARGS...]: submits the array (one task
# a shard, $cpus CPUs each, logs in $out/logs) and the merge job, with the caller's $out, $shards,
# $cpus and partition (an array, empty or (--partition P)); prints "array ID" and "merge ID".
# shellcheck disable=SC2154  # out, shards, cpus and partition are the caller's
submit_array_then_merge() {
  local array_script="$1" merge_script="$2" array merge
  shift 2
  mkdir -p "$out/logs"
  array=$(sbatch --parsable --export=ALL "${partition[@]}" --array="0-$((shards - 1))" \
    --cpus-per-task="$cpus" -o "$out/logs/shard-%a.out" -e "$out/logs/shard-%a.err" \
    "$@" "$array_script")
  array="${array%%;*}"
  merge=$(sbatch --parsable --export=ALL "${partition[@]}" --dependency="afterok:$array" \
    --kill-on-invalid-dep=yes --cpus-per-task=1 -o "$out/logs/merge.out" \
    -e "$out/logs/merge.err" "$@" "$merge_script")
  merge="${merge%%;*}"
  echo "array $array"
  echo "merge $merge"
}
