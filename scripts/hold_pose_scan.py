#!/usr/bin/env python3
"""Robustness scan of a hold scenario's grasp position (how the hand poses of experiments/hold/
were chosen): shifts the grasp over a grid along two world axes, and for each shift runs the
grasp and its 6 neighbours 3 mm away (orangesim hold --perturb) and prints how many held.

Usage: scripts/hold_pose_scan.py SCENARIO AXIS1 OFFSETS1 AXIS2 OFFSETS2 [PERTURB]
  e.g. scripts/hold_pose_scan.py foam_brick_hand x -0.02,-0.01,0 z -0.02,-0.01,0
Offsets in metres, comma-separated; axes x, y or z. Needs build/orangesim."""
import itertools
import json
import os
import re
import subprocess
import sys
import tempfile

if len(sys.argv) < 6:
    sys.exit(__doc__)
name, a1, o1, a2, o2 = sys.argv[1:6]
perturb = sys.argv[6] if len(sys.argv) > 6 else "0.003"
root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
src = open(os.path.join(root, "experiments", "hold", name + ".yaml")).read()
m = re.search(r"position: \[([-0-9.]+), ([-0-9.]+), ([-0-9.]+)\]", src)
if not m:
    sys.exit("no 'position: [x, y, z]' grasp line in " + name + ".yaml")
base = [float(v) for v in m.groups()]
axis = {"x": 0, "y": 1, "z": 2}
with tempfile.TemporaryDirectory() as tmp:
    for d1, d2 in itertools.product(map(float, o1.split(",")), map(float, o2.split(","))):
        p = list(base)
        p[axis[a1]] += d1
        p[axis[a2]] += d2
        text = src[: m.start()] + "position: [%.4f, %.4f, %.4f]" % tuple(p) + src[m.end():]
        path = os.path.join(tmp, "scan.yaml")
        open(path, "w").write(text)
        out = subprocess.run([os.path.join(root, "build", "orangesim"), "hold", path, "--root", root,
                              "--perturb", perturb], capture_output=True, text=True, check=True).stdout
        rows = [json.loads(line) for line in out.splitlines() if line.startswith("{")]
        print("%s%+.4f %s%+.4f -> [%.4f, %.4f, %.4f]: %d/%d held" %
              (a1, d1, a2, d2, p[0], p[1], p[2], sum(r["held"] for r in rows), len(rows)), flush=True)
