#!/usr/bin/env python3
"""Compares two generated datasets file by file: the same files, byte for byte, except the
wall-clock fields of the scene files and the generation log (and the log's line order, which
follows the workers). Prints each file that differs; exits 1 when any does.

Usage: scripts/compare_datasets.py DIR_A DIR_B
"""
import json
import os
import sys

TIMING = ("seconds", "trial_seconds")


def files(root):
    out = {}
    for folder, _, names in os.walk(root):
        for name in names:
            path = os.path.join(folder, name)
            out[os.path.relpath(path, root)] = path
    return out


def without_timing(value):
    if isinstance(value, dict):
        return {k: without_timing(v) for k, v in value.items() if k not in TIMING}
    if isinstance(value, list):
        return [without_timing(v) for v in value]
    return value


def same(rel, a, b):
    if a == b:
        return True
    if rel.endswith("_scene.json"):
        return without_timing(json.loads(a)) == without_timing(json.loads(b))
    if rel.endswith("generation_log.jsonl"):
        def lines(text):
            return sorted(json.dumps(without_timing(json.loads(line)), sort_keys=True)
                          for line in text.splitlines() if line.strip())
        return lines(a) == lines(b)
    return False


def main():
    if len(sys.argv) != 3:
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    a, b = files(sys.argv[1]), files(sys.argv[2])
    differ = sorted(set(a) ^ set(b))
    for rel in differ:
        print(f"only in one: {rel}")
    for rel in sorted(set(a) & set(b)):
        with open(a[rel], "rb") as fa, open(b[rel], "rb") as fb:
            if not same(rel, fa.read(), fb.read()):
                print(f"differs: {rel}")
                differ.append(rel)
    print(f"compare_datasets: {len(a)} and {len(b)} files, {len(differ)} differ "
          "(timing fields aside)")
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
