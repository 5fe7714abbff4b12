#!/usr/bin/env python3
"""What a contact pre-check would keep of a dataset's candidates: reads the
<stem>_candidates.jsonl files that `orangesim dataset generate --log-candidates` writes (every
candidate executed, its contact angle and its first jaw's outcome) and prints the success rate per
contact-angle band, then for each threshold the share of candidates kept, the share of the
successful ones kept, and the success rate among the kept.

Usage: scripts/candidate_stats.py DATASET_DIR [--thresholds 20,30,40,50,60]
"""
import argparse
import glob
import json
import os
import sys
from collections import defaultdict


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("dataset")
    parser.add_argument("--thresholds", default="15,20,30,40,50,60,75")
    args = parser.parse_args()
    rows = []
    families = defaultdict(lambda: [0, 0])
    for path in glob.glob(os.path.join(args.dataset, "*", "*_candidates.jsonl")):
        family = os.path.basename(os.path.dirname(path)).split("_", 1)[-1]
        with open(path, encoding="utf-8") as f:
            for line in f:
                r = json.loads(line)
                rows.append(r)
                families[family][0] += r["success"]
                families[family][1] += 1
    if not rows:
        print(f"candidate_stats: no *_candidates.jsonl under {args.dataset} "
              "(generate with --log-candidates)", file=sys.stderr)
        return 2
    successes = sum(r["success"] for r in rows)
    print(f"{len(rows)} executed candidates, {successes} successful "
          f"({100 * successes / len(rows):.1f} %)")
    print("\n| family | candidates | success |\n| --- | --- | --- |")
    for family, (ok, n) in sorted(families.items()):
        print(f"| {family} | {n} | {100 * ok / n:.1f} % |")
    print("\n| contact angle | candidates | success |\n| --- | --- | --- |")
    for lo in range(0, 90, 10):
        band = [r for r in rows if lo <= r["contact_angle_deg"] < lo + 10]
        if band:
            ok = sum(r["success"] for r in band)
            print(f"| {lo}-{lo + 10} deg | {len(band)} | {100 * ok / len(band):.1f} % |")
    print("\n| keep at most | candidates kept | successes kept | success among kept |\n"
          "| --- | --- | --- | --- |")
    for t in (float(x) for x in args.thresholds.split(",")):
        kept = [r for r in rows if r["contact_angle_deg"] <= t]
        ok = sum(r["success"] for r in kept)
        print(f"| {t:.0f} deg | {100 * len(kept) / len(rows):.1f} % | "
              f"{100 * ok / max(1, successes):.1f} % | {100 * ok / max(1, len(kept)):.1f} % |")
    worst = max((r["contact_angle_deg"] for r in rows if r["success"]), default=0)
    print(f"\nThe largest contact angle of a successful candidate: {worst:.1f} deg")
    return 0


if __name__ == "__main__":
    sys.exit(main())
