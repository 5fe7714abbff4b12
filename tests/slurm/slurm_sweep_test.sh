#!/usr/bin/env bash
# The sweep's cluster path, for real: a one-node Slurm cluster started on this machine
# (scripts/slurm/local-cluster.sh: munged, slurmctld, slurmd as plain processes), a small hold
# sweep submitted as a 2-task job array with its dependent merge + report job
# (scripts/slurm/submit-sweep.sh), and the merged records compared with the same sweep run here
# with --jobs 1, timing fields aside; then a tiny `dataset generate` sharded the same way
# (submit-dataset.sh) against the same set made here. Usage: slurm_sweep_test.sh BINARY SOURCE_DIR
set -euo pipefail
binary="$1"
root="$2"
# Slurm starts jobs as their users, so its daemons need root; elsewhere the test is skipped
# (ctest's SKIP_RETURN_CODE). CI runs as root, with the packages scripts/setup.sh installs.
[ "$(id -u)" = 0 ] || { echo "slurm_sweep_test: skipped, not root"; exit 77; }
tmp="$(mktemp -d /tmp/orangesim_slurm.XXXXXX)"
cluster="$tmp/cluster"
cleanup() {
  "$root/scripts/slurm/local-cluster.sh" stop "$cluster" || true
  rm -rf "$tmp"
}
trap cleanup EXIT

eval "$("$root/scripts/slurm/local-cluster.sh" start "$cluster")"
sinfo -N

cat > "$tmp/sweep.yaml" <<YAML
name: slurm_test
holds: [$root/experiments/hold/foam_brick_gripper.yaml, $root/experiments/hold/mug_gripper.yaml]
trials: 2
jitter: 0.004
seeds: per_point
set: {judge.hold_time: 1}
axes:
  - {key: object_friction, values: [0.005, 0.8]}
YAML

ids="$(ORANGESIM_ROOT="$root" "$root/scripts/slurm/submit-sweep.sh" "$tmp/sweep.yaml" 2 \
  --out "$tmp/cluster_out" --cpus 1 --binary "$binary" --no-plots)"
echo "$ids"
# Waits for job $1 to leave the queue (at most 120 s), then checks that every job so far ended
# COMPLETED ($2 of them, by the job completion log).
wait_for() {
  for _ in $(seq 1 600); do
    [ -z "$(squeue -h -j "$1" 2>/dev/null)" ] && break
    sleep 0.2
  done
  if [ -n "$(squeue -h -j "$1" 2>/dev/null)" ]; then
    echo "slurm_sweep_test: job $1 did not finish in 120 s" >&2
    squeue >&2
    exit 1
  fi
  if grep -v "JobState=COMPLETED" "$cluster/logs/jobcomp.txt" | grep -q JobState; then
    echo "slurm_sweep_test: a job did not complete" >&2
    cat "$cluster/logs/jobcomp.txt" "$tmp"/*/logs/* >&2 || true
    exit 1
  fi
  [ "$(grep -c "JobState=COMPLETED" "$cluster/logs/jobcomp.txt")" = "$2" ] ||
    { echo "slurm_sweep_test: expected $2 completed jobs" >&2; cat "$cluster/logs/jobcomp.txt" >&2; exit 1; }
}
wait_for "$(echo "$ids" | awk '/^merge/ {print $2}')" 3
test -f "$tmp/cluster_out/merged/report.md"

"$binary" sweep "$tmp/sweep.yaml" --jobs 1 --out "$tmp/local" > /dev/null
python3 - "$tmp/cluster_out/merged/trials.jsonl" "$tmp/local/trials.jsonl" <<'PY'
import json, sys
TIMING = {"wall_time_s", "times_s", "plan_s"}
def strip(v):
    if isinstance(v, dict):
        return {k: strip(x) for k, x in v.items() if k not in TIMING}
    if isinstance(v, list):
        return [strip(x) for x in v]
    return v
def records(path):
    out = {}
    for line in open(path):
        if line.strip():
            r = json.loads(line)
            out[(r["point"], r["case"], r["arm"], r["trial"])] = strip(r)
    return out
cluster, local = records(sys.argv[1]), records(sys.argv[2])
assert len(local) == 8, f"the local sweep has {len(local)} trials, not 8"
assert cluster == local, "the cluster's merged records differ from the local run's"
print(f"slurm_sweep_test: the cluster's {len(cluster)} merged records equal the local run's")
PY

# The same two commands shard dataset generation: two shards of a two-object set, merged.
# shellcheck disable=SC2054  # box,cylinder is one value
generate=(--images 2 --views 1 --objects box,cylinder --size 128 --centers 4 --angles 2 --jaws 2)
ids="$(ORANGESIM_ROOT="$root" "$root/scripts/slurm/submit-dataset.sh" "$tmp/set" 2 --cpus 1 \
  --binary "$binary" -- "${generate[@]}")"
echo "$ids"
wait_for "$(echo "$ids" | awk '/^merge/ {print $2}')" 6
"$binary" dataset generate --out "$tmp/set_local" --jobs 1 --no-progress "${generate[@]}" > /dev/null
python3 - "$tmp/set/merged" "$tmp/set_local" <<'PY'
import os, sys
def files(folder):
    out = {}
    for d, _, names in os.walk(folder):
        for n in names:
            rel = os.path.relpath(os.path.join(d, n), folder)
            if os.path.dirname(rel) == "":
                continue  # generation.json and the log: not the images
            # A scene file's statistics hold the wall time its image took.
            out[rel] = b"" if n.endswith("_scene.json") else open(os.path.join(d, n), "rb").read()
    return out
cluster, local = files(sys.argv[1]), files(sys.argv[2])
assert cluster.keys() == local.keys(), f"files differ: {sorted(cluster.keys() ^ local.keys())}"
bad = [k for k in cluster if cluster[k] != local[k]]
assert not bad, f"contents differ: {bad}"
print(f"slurm_sweep_test: the cluster's merged set ({len(cluster)} files) equals the local one")
PY
