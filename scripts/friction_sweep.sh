#!/usr/bin/env bash
# Hold success against the object's lateral friction for the gripper on the chips can and the
# cracker box, next to Coulomb's prediction 2*mu*F >= m*g with F = 16 N per finger.
# Usage: scripts/friction_sweep.sh [out.csv]   (prints a Markdown table; writes the CSV)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="$here/build/orangesim"
out="${1:-$here/results/friction_sweep.csv}"
mkdir -p "$(dirname "$out")"
echo "object,mass_kg,mu,coulomb_min_mu,coulomb_says,held,reason,grip_force_n,commanded_force_n,slip_mm" > "$out"
echo "| object | μ | Coulomb (2μ·16 N ≥ mg) | simulated | reason | contact force (N) | slip (mm) |"
echo "| --- | --- | --- | --- | --- | --- | --- |"
for spec in "chips_can_gripper:0.205" "cracker_box_gripper:0.411"; do
  name="${spec%%:*}"; mass="${spec##*:}"
  for mu in 0.02 0.04 0.05 0.06 0.07 0.08 0.10 0.12 0.14 0.16 0.20 0.30 0.50 0.70 1.00; do
    json="$("$bin" hold "$here/experiments/hold/$name.yaml" --friction "$mu")"
    python3 - "$json" "$name" "$mass" "$mu" "$out" <<'PY'
import json, sys
d = json.loads(sys.argv[1]); name, mass, mu, out = sys.argv[2], float(sys.argv[3]), float(sys.argv[4]), sys.argv[5]
need = mass * 9.81 / (2 * 16.0)
says = "hold" if mu >= need else "slip"
with open(out, "a") as f:
    f.write("%s,%g,%g,%.4f,%s,%s,%s,%.2f,%.2f,%.2f\n" % (name, mass, mu, need, says, d["held"], d["reason"],
            d["grip_force_n"], d["commanded_force_n"], 1000 * d["slip_m"]))
print("| %s | %.2f | %s (μ ≥ %.3f) | %s | %s | %.1f | %.1f |" % (name.replace("_gripper", ""), mu, says, need,
      "held" if d["held"] else "failed", d["reason"], d["grip_force_n"], 1000 * d["slip_m"]))
PY
  done
done
