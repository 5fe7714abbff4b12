#!/usr/bin/env python3
"""Each object's success against friction beside Coulomb's estimate, from a friction sweep.

Usage: coulomb_table.py DIR   (a folder `orangesim sweep` wrote, swept over object_friction)

Coulomb's estimate of the friction a grasp needs: the object's weight m g over the summed normal
force the fingers press with, mu* = m g / N (the judge's grip_force_n, median over the held
trials at the highest friction swept). A grasp whose contacts press horizontally holds from mu*
up; one that also cradles the object from below needs less. Prints a Markdown table: per arm and
object, m, N, mu*, and the held trials at each swept value.
"""
import json
import os
import re
import statistics
import sys
from collections import defaultdict

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
G = 9.81


def mass_of(case):
    """The object's mass (kg) from its URDF: a robot sweep's case is the object id, a hold
    sweep's the scenario name (object id without its number, then the effector)."""
    for folder in sorted(os.listdir(os.path.join(ROOT, "objects"))):
        if folder == case or case.startswith(folder.split("_", 1)[-1] + "_"):
            with open(os.path.join(ROOT, "objects", folder, folder + ".urdf")) as f:
                return folder, float(re.search(r'<mass value="([0-9.eE+-]+)"', f.read()).group(1))
    return case, float("nan")


def grip(record):
    h = record["record"]
    return h.get("grip_force_n", h.get("hold", {}).get("grip_force_n", 0.0))


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    folder = sys.argv[1]
    rows = [json.loads(line) for line in open(os.path.join(folder, "trials.jsonl")) if line.strip()]
    values = sorted({r["values"]["object_friction"] for r in rows})
    held = defaultdict(lambda: defaultdict(int))
    trials = defaultdict(lambda: defaultdict(int))
    forces = defaultdict(list)
    for r in rows:
        key = (r["arm"], r["case"])
        mu = r["values"]["object_friction"]
        trials[key][mu] += 1
        held[key][mu] += r["success"]
        if r["success"] and mu == values[-1]:
            forces[key].append(grip(r))
    print("| arm | object | m (kg) | N (N) | mu* = m g / N | " +
          " | ".join(f"{v:g}" for v in values) + " |")
    print("|---" * (5 + len(values)) + "|")
    for key in sorted(trials):
        arm, case = key
        name, m = mass_of(case)
        n = statistics.median(forces[key]) if forces[key] else float("nan")
        mu_star = m * G / n if forces[key] else float("nan")
        cells = " | ".join(f"{held[key][v]}/{trials[key][v]}" for v in values)
        print(f"| {arm} | {name} | {m:.3f} | {n:.1f} | {mu_star:.3f} | {cells} |")


if __name__ == "__main__":
    main()
