#!/usr/bin/env python3
"""Training curves of one or more models as an SVG (no plotting library needed) and a Markdown
table: validation IoU>0.25 and validation loss per epoch, read from each model's train_log.jsonl.

Usage: scripts/plot_training.py OUT.svg MODEL_DIR[=LABEL] [MODEL_DIR[=LABEL] ...]
"""
import json
import sys

COLOURS = ["#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e"]


def read_log(model_dir):
    with open(f"{model_dir}/train_log.jsonl") as f:
        return [json.loads(line) for line in f if line.strip()]


def panel(x0, y0, w, h, series, key, title, y_max, fmt):
    """One chart: each series' `key` against the epoch, in a w x h box at (x0, y0)."""
    out = [f'<rect x="{x0}" y="{y0}" width="{w}" height="{h}" fill="none" stroke="#888"/>',
           f'<text x="{x0 + w / 2}" y="{y0 - 8}" text-anchor="middle" font-size="14">{title}</text>']
    epochs = max(len(s[1]) for s in series)
    for k in range(5):
        value = y_max * k / 4
        y = y0 + h - h * k / 4
        out.append(f'<text x="{x0 - 6}" y="{y + 4}" text-anchor="end" font-size="11">'
                   f'{fmt(value)}</text>')
        out.append(f'<line x1="{x0}" y1="{y}" x2="{x0 + w}" y2="{y}" stroke="#eee"/>')
    for e in range(epochs):
        x = x0 + w * (e + 0.5) / epochs
        out.append(f'<text x="{x}" y="{y0 + h + 14}" text-anchor="middle" font-size="11">{e + 1}'
                   '</text>')
    for i, (label, log) in enumerate(series):
        points = []
        for e, r in enumerate(log):
            v = r.get(key)
            if v is None:
                continue
            points.append(f"{x0 + w * (e + 0.5) / epochs:.1f},"
                          f"{y0 + h - h * min(v, y_max) / y_max:.1f}")
        colour = COLOURS[i % len(COLOURS)]
        out.append(f'<polyline points="{" ".join(points)}" fill="none" stroke="{colour}" '
                   'stroke-width="2"/>')
    out.append(f'<text x="{x0 + w / 2}" y="{y0 + h + 30}" text-anchor="middle" font-size="12">'
               'epoch</text>')
    return out


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    series = []
    for arg in sys.argv[2:]:
        model, _, label = arg.partition("=")
        series.append((label or model, read_log(model)))
    loss_max = max(r["val_loss"] for _, log in series for r in log if r.get("val_loss"))
    svg = ['<svg xmlns="http://www.w3.org/2000/svg" width="760" height="330" '
           'font-family="sans-serif">', '<rect width="760" height="330" fill="white"/>']
    svg += panel(60, 40, 300, 220, series, "val_iou_0.25", "validation IoU > 0.25", 1.0,
                 lambda v: f"{100 * v:.0f} %")
    svg += panel(440, 40, 300, 220, series, "val_loss", "validation loss", loss_max,
                 lambda v: f"{v:.2f}")
    for i, (label, _) in enumerate(series):
        colour = COLOURS[i % len(COLOURS)]
        svg.append(f'<rect x="{60 + 200 * i}" y="300" width="14" height="4" fill="{colour}"/>')
        svg.append(f'<text x="{80 + 200 * i}" y="306" font-size="12">{label}</text>')
    svg.append("</svg>")
    with open(sys.argv[1], "w") as f:
        f.write("\n".join(svg) + "\n")
    # The same numbers as a table, one row per epoch.
    print("| epoch | " + " | ".join(f"{l}: train loss | val loss | val IoU>0.25" for l, _ in series)
          + " |")
    print("| --- |" + " --- | --- | --- |" * len(series))
    for e in range(max(len(log) for _, log in series)):
        cells = []
        for _, log in series:
            if e < len(log):
                r = log[e]
                cells += [f"{r['train_loss']:.4f}", f"{r['val_loss']:.4f}",
                          f"{100 * r['val_iou_0.25']:.0f} %"]
            else:
                cells += ["", "", ""]
        print(f"| {e + 1} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
