#!/usr/bin/env python3
"""Writes the records that tests/cli/golden_records_test.cc holds the program to: the robot
experiment's trials on seed 1 (experiments/ycb_per_arm.yaml, the shipped model), one file per class
of CPU (AVX-512 or AVX2, which round the network's floats each their own way), and the scripted
holds of experiments/hold/, each with its timing fields removed.

Rerun it only when a change is meant to change what the simulator does, and say so in the
commit: the records are what "behaviour unchanged" is checked against.

Usage: scripts/golden_records.py [--binary build/orangesim] [--jobs 2] [--only holds|robot]
                                 [--out DIR] [--isa avx2]

--isa avx2 writes the AVX2 machines' robot records on an AVX-512 machine: oneDNN and ATen are
capped at AVX2 (ONEDNN_MAX_CPU_ISA, ATEN_CPU_CAPABILITY), which on the session-11 machine gave
the AVX2 machine's 50 records exactly.
"""
import argparse
import glob
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "tests", "cli", "testdata")  # --out changes it

# Wall-clock fields: they differ run to run; everything else must not.
TIMING_KEYS = {"times_s", "plan_s", "wall_time_s"}


def without_timing(value):
    if isinstance(value, dict):
        return {k: without_timing(v) for k, v in value.items() if k not in TIMING_KEYS}
    if isinstance(value, list):
        return [without_timing(v) for v in value]
    return value


def write_lines(path, records):
    with open(path, "w", encoding="utf-8") as f:
        for r in records:
            f.write(json.dumps(without_timing(r), separators=(",", ":"), sort_keys=True) + "\n")
    print(f"golden_records: wrote {len(records)} records to {os.path.relpath(path, ROOT)}")


def holds(binary):
    records = []
    for scenario in sorted(glob.glob(os.path.join(ROOT, "experiments", "hold", "*.yaml"))):
        out = subprocess.run([binary, "hold", scenario], check=True, capture_output=True,
                             text=True).stdout
        records += [json.loads(line) for line in out.splitlines() if line.startswith("{")]
    write_lines(os.path.join(OUT, "holds.jsonl"), records)


def cpu_vector_class():
    """"avx512" or "avx2", as orange::cpuVectorClass() tells them apart: the robot's records run
    a network, whose floats round one way on each."""
    with open("/proc/cpuinfo", encoding="utf-8") as f:
        flags = next((line.split(":", 1)[1].split() for line in f if line.startswith("flags")), [])
    return "avx512" if "avx512f" in flags else "avx2"


def robot(binary, jobs, isa):
    env = dict(os.environ)
    if isa == "avx2":
        env.update(ONEDNN_MAX_CPU_ISA="AVX2", DNNL_MAX_CPU_ISA="AVX2", ATEN_CPU_CAPABILITY="avx2")
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([binary, "run", os.path.join(ROOT, "experiments", "ycb_per_arm.yaml"),
                        "--seed", "1", "--jobs", str(jobs), "--no-images", "--out", tmp],
                       check=True, env=env)
        with open(os.path.join(tmp, "trials.jsonl"), encoding="utf-8") as f:
            records = [json.loads(line) for line in f if line.strip()]
    # Workers finish in any order; the test sorts the same way.
    records.sort(key=lambda r: (r["arm"], r["object"], r["trial"]))
    name = isa or cpu_vector_class()
    write_lines(os.path.join(OUT, f"ycb_per_arm_seed1.{name}.jsonl"), records)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--binary", default=os.path.join(ROOT, "build", "orangesim"))
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--only", choices=["holds", "robot"])
    parser.add_argument("--out", help="write here instead of tests/cli/testdata (to compare)")
    parser.add_argument("--isa", choices=["avx2"],
                        help="cap the vector instructions: another class's records")
    args = parser.parse_args()
    global OUT
    if args.out:
        OUT = os.path.abspath(args.out)
    os.makedirs(OUT, exist_ok=True)
    if args.only in (None, "holds"):
        holds(args.binary)
    if args.only in (None, "robot"):
        robot(args.binary, args.jobs, args.isa)
    return 0


if __name__ == "__main__":
    sys.exit(main())
