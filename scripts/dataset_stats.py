#!/usr/bin/env python3
"""Statistics of a dataset made by `orangesim dataset generate`, from its scene files: per object
family and per camera tilt (10-degree bins), the images, the candidates executed with the first
jaw, the share that succeeded, grasp lines per image and the images left without any grasp.
Prints Markdown tables (the ones in docs/RESULTS.md).

Usage: scripts/dataset_stats.py DATASET_DIR
"""
import glob
import json
import math
import os
import sys
from collections import defaultdict


def tilt_deg(rotation):
    """Angle between the optical axis (third column of the row-major rotation) and straight
    down."""
    down = -rotation[8]
    return math.degrees(math.acos(max(-1.0, min(1.0, down))))


def table(title, groups, order):
    print(f"| {title} | images | candidates | succeeded | lines per image | images without a grasp |")
    print("| --- | --- | --- | --- | --- | --- |")
    total = defaultdict(int)
    for key in order:
        g = groups[key]
        for k, v in g.items():
            total[k] += v
        print(row(key, g))
    print(row("all", total))
    print()


def row(name, g):
    share = 100.0 * g["successes"] / g["candidates"] if g["candidates"] else 0.0
    empty = 100.0 * g["empty"] / g["images"] if g["images"] else 0.0
    lines = g["lines"] / g["images"] if g["images"] else 0.0
    return (f"| {name} | {g['images']} | {g['candidates']} | {share:.0f} % | {lines:.1f} | "
            f"{empty:.0f} % |")


def main():
    if len(sys.argv) != 2 or not os.path.isdir(sys.argv[1]):
        sys.exit(__doc__.strip())
    files = sorted(glob.glob(os.path.join(sys.argv[1], "*", "*_scene.json")))
    by_family, by_tilt = defaultdict(lambda: defaultdict(int)), defaultdict(lambda: defaultdict(int))
    done = 0
    for path in files:
        # An image is done once its grasps file exists (the generator writes it last).
        if not os.path.exists(path[: -len("_scene.json")] + "_grasps.txt"):
            continue
        with open(path) as f:
            scene = json.load(f)
        s = scene["statistics"]
        tilt = tilt_deg(scene["camera"]["pose"]["rotation"])
        bucket = f"{10 * int(tilt // 10)}-{10 * int(tilt // 10) + 10} deg"
        for groups, key in ((by_family, scene["object"]["family"]), (by_tilt, bucket)):
            g = groups[key]
            g["images"] += 1
            g["candidates"] += s["candidates"]
            g["successes"] += s["successes"]
            g["lines"] += s["lines"]
            g["empty"] += 1 if s["lines"] == 0 else 0
        done += 1
    if done == 0:
        sys.exit(f"{sys.argv[1]}: no finished image (no *_scene.json beside a *_grasps.txt)")
    print(f"{done} images in {sys.argv[1]}\n")
    table("family", by_family, sorted(by_family))
    table("camera tilt", by_tilt, sorted(by_tilt, key=lambda k: int(k.split("-")[0])))


if __name__ == "__main__":
    main()
