#!/usr/bin/env bash
# The table of the 10 scripted holds (docs/RESULTS.md): each scenario of experiments/hold/ at
# its grasp, and how many of the grasp and its 6 neighbours 3 mm away hold (--perturb 0.003;
# not for the whole robot, whose grasp is fixed).
# Usage: scripts/holds_table.sh   (prints Markdown; needs build/orangesim)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="$here/build/orangesim"
echo "| object | end effector | held | held for (s) | slip (mm) | contact normal force, sum (N) | finger motors' force (N) | contact points | wall time (s) | held within ±3 mm (\`--perturb 0.003\`) |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
for f in "$here"/experiments/hold/*.yaml; do
  perturb=(--perturb 0.003)
  grep -q "^effector: robot_gripper" "$f" && perturb=()  # the robot's grasp is not moved
  "$bin" hold "$f" "${perturb[@]}" | python3 -c '
import json, sys
rows = [json.loads(l) for l in sys.stdin if l.startswith("{")]
d = rows[0]  # the grasp itself; the rest are its neighbours
name = d["scenario"]; obj = name.rsplit("_", 1)[0]
print("| %s | %s | %s | %.1f | %.1f | %.1f | %.1f | %.1f | %.2f | %d/%d |" % (obj, d["effector"],
      "yes" if d["held"] else "no (%s)" % d["reason"], d["held_for_s"], 1000 * d["slip_m"],
      d["grip_force_n"], d["commanded_force_n"], d["mean_contacts"], d["wall_time_s"],
      sum(r["held"] for r in rows), len(rows)) if len(rows) > 1 else "| %s | %s | %s | %.1f | %.1f | %.1f | %.1f | %.1f | %.2f | — |" % (obj, d["effector"],
      "yes" if d["held"] else "no (%s)" % d["reason"], d["held_for_s"], 1000 * d["slip_m"],
      d["grip_force_n"], d["commanded_force_n"], d["mean_contacts"], d["wall_time_s"]))'
done
