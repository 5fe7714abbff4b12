#!/usr/bin/env python3
"""Plots of a sweep's report (orangesim sweep report DIR writes report.csv and outcomes.csv).

Usage: plot_sweep.py DIR   ->   DIR/plots/*.png and *.svg (matplotlib, Debian's python3-matplotlib)

- success_<axis>: success rate against each swept value, one line per arm, Wilson 95 % intervals
  as error bars (with other axes, one line per arm and value of the others);
- success_<axis>_<arm>_objects: the same per object;
- outcomes: the outcome mix of each point, per arm (stacked bars);
- heatmap_<arm>: with two axes on a grid (not zipped), the success rate over it;
- epsilon_<axis>, pull_<axis>: the grasp margins (the mean Ferrari-Canny epsilon of the judged
  holds, the mean pull they resisted when the sweep disturbs them) against each swept value.
"""
import csv
import json
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")  # headless: no display
import matplotlib.pyplot as plt  # noqa: E402

ARM_LABEL = {"left": "left arm (gripper)", "right": "right arm (hand)"}


def number(text):
    try:
        return float(text)
    except ValueError:
        return None


def save(fig, folder, stem):
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(folder, f"{stem}.{ext}"), dpi=120, bbox_inches="tight")
    plt.close(fig)


def axis_values(rows, axis):
    values = []
    for r in rows:
        if r[axis] not in values:
            values.append(r[axis])
    return values


def positions(values):
    """Numeric values where they all are numbers, else their order."""
    nums = [number(v) for v in values]
    if all(n is not None for n in nums):
        return nums, None
    return list(range(len(values))), values


def zipped(rows, axes):
    """Whether the axes were zipped (combine: zip): they all change together, point by point,
    so a point has one value of each and there is no grid to group by or draw."""
    points = {tuple(r[a] for a in axes) for r in rows}
    return len(axes) > 1 and all(len(axis_values(rows, a)) == len(points) for a in axes)


def grouping(rows, axes, axis):
    """The axes whose values split the lines of a plot against `axis`: the others of a grid;
    none when zipped."""
    return [] if zipped(rows, axes) else [a for a in axes if a != axis]


def success_plots(rows, axes, out, by_object):
    arms = sorted({r["arm"] for r in rows})
    for axis in axes:
        others = grouping(rows, axes, axis)
        groups = sorted({tuple(r[a] for a in others) for r in rows})
        cases = sorted({r["case"] for r in rows if r["case"] != "all"}) if by_object else ["all"]
        for arm in arms if by_object else [None]:
            fig, ax = plt.subplots(figsize=(6.4, 4.0))
            for line_arm in [arm] if by_object else arms:
                for case in cases:
                    for g in groups:
                        pts = [r for r in rows if r["arm"] == line_arm and r["case"] == case
                               and tuple(r[a] for a in others) == g]
                        if not pts:
                            continue
                        xs, labels = positions([p[axis] for p in pts])
                        rate = [float(p["rate"]) for p in pts]
                        lo = [rt - float(p["wilson_low"]) for rt, p in zip(rate, pts)]
                        hi = [float(p["wilson_high"]) - rt for rt, p in zip(rate, pts)]
                        name = case if by_object else ARM_LABEL.get(line_arm, line_arm)
                        if g:
                            name += " (" + ", ".join(f"{a}={v}" for a, v in zip(others, g)) + ")"
                        ax.errorbar(xs, rate, yerr=[lo, hi], marker="o", capsize=3, label=name)
                        if labels:
                            ax.set_xticks(xs, labels)
            ax.set_xlabel(axis)
            ax.set_ylabel("held for the hold time (fraction of trials)")
            ax.set_ylim(-0.02, 1.02)
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7)
            title = f"success against {axis}"
            if by_object:
                title += f": {ARM_LABEL.get(arm, arm)}, per object"
            ax.set_title(title + " (Wilson 95 % intervals)", fontsize=9)
            stem = f"success_{axis}" + (f"_{arm}_objects" if by_object else "")
            save(fig, out, stem.replace(".", "_"))


def margin_plots(rows, axes, out, column, ylabel, stem):
    rows = [r for r in rows if r.get(column, "") != ""]
    if not rows:
        return
    for axis in axes:
        fig, ax = plt.subplots(figsize=(6.4, 4.0))
        for arm in sorted({r["arm"] for r in rows}):
            pts = [r for r in rows if r["arm"] == arm]
            xs, labels = positions([p[axis] for p in pts])
            ax.plot(xs, [float(p[column]) for p in pts], marker="o",
                    label=ARM_LABEL.get(arm, arm))
            if labels:
                ax.set_xticks(xs, labels)
        ax.set_xlabel(axis)
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
        ax.set_title(f"{ylabel} against {axis}", fontsize=9)
        save(fig, out, f"{stem}_{axis}".replace(".", "_"))


def outcome_plot(outcomes, axes, out):
    arms = sorted({r["arm"] for r in outcomes})
    reasons = sorted({r["reason"] for r in outcomes})
    points = sorted({int(r["point"]) for r in outcomes})
    label = {int(r["point"]): ", ".join(r[a] for a in axes) for r in outcomes}
    fig, axs = plt.subplots(1, len(arms), figsize=(5.0 * len(arms), 4.0), squeeze=False)
    for ax, arm in zip(axs[0], arms):
        count = defaultdict(int)
        for r in outcomes:
            if r["arm"] == arm:
                count[(int(r["point"]), r["reason"])] += int(r["count"])
        bottom = [0] * len(points)
        for reason in reasons:
            h = [count[(p, reason)] for p in points]
            ax.bar(range(len(points)), h, bottom=bottom, label=reason)
            bottom = [b + x for b, x in zip(bottom, h)]
        ax.set_xticks(range(len(points)), [label[p] for p in points], rotation=45, fontsize=7)
        ax.set_xlabel(", ".join(axes))
        ax.set_ylabel("trials")
        ax.set_title(f"outcomes: {ARM_LABEL.get(arm, arm)}", fontsize=9)
        ax.legend(fontsize=7)
    save(fig, out, "outcomes")


def heatmaps(rows, axes, out):
    if len(axes) != 2 or zipped(rows, axes):
        return
    a, b = axes
    for arm in sorted({r["arm"] for r in rows}):
        pts = [r for r in rows if r["arm"] == arm and r["case"] == "all"]
        av, bv = axis_values(pts, a), axis_values(pts, b)
        grid = [[float("nan")] * len(av) for _ in bv]
        for r in pts:
            grid[bv.index(r[b])][av.index(r[a])] = float(r["rate"])
        fig, ax = plt.subplots(figsize=(5.5, 4.2))
        im = ax.imshow(grid, origin="lower", vmin=0, vmax=1, cmap="viridis", aspect="auto")
        ax.set_xticks(range(len(av)), av, rotation=45)
        ax.set_yticks(range(len(bv)), bv)
        ax.set_xlabel(a)
        ax.set_ylabel(b)
        for i, row in enumerate(grid):
            for j, v in enumerate(row):
                ax.text(j, i, f"{v:.2f}", ha="center", va="center", fontsize=7, color="w")
        fig.colorbar(im, ax=ax, label="success rate")
        ax.set_title(f"success rate: {ARM_LABEL.get(arm, arm)}", fontsize=9)
        save(fig, out, f"heatmap_{arm}")


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    folder = sys.argv[1]
    with open(os.path.join(folder, "sweep.json")) as f:
        axes = json.load(f)["axes"]
    with open(os.path.join(folder, "report.csv")) as f:
        rows = list(csv.DictReader(f))
    with open(os.path.join(folder, "outcomes.csv")) as f:
        outcomes = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{folder}/report.csv: no trials to plot")
    out = os.path.join(folder, "plots")
    os.makedirs(out, exist_ok=True)
    overall = [r for r in rows if r["case"] == "all"]
    success_plots(overall, axes, out, by_object=False)
    success_plots(rows, axes, out, by_object=True)
    outcome_plot(outcomes, axes, out)
    margin_plots(overall, axes, out, "mean_epsilon", "mean epsilon (Ferrari-Canny, L1)", "epsilon")
    margin_plots(overall, axes, out, "mean_pull_n", "mean pull resisted (N)", "pull")
    heatmaps(rows, axes, out)
    print(f"plot_sweep.py: plots in {out}")


if __name__ == "__main__":
    main()
