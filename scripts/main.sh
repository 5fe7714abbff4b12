#!/usr/bin/env bash
# Set-up (Debian packages + build) and the main job: the paper's per-arm YCB robot experiment
# (experiments/ycb_per_arm.yaml) with the shipped default model, on every core. Results go to
# results/ycb_per_arm/: trials.jsonl (one line per trial), summary.md and summary.csv (the
# per-object, per-arm table beside the paper's), images/. A stopped run goes on where it was
# when started again (--resume); delete the folder to run it afresh.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/setup.sh" "$@"
"$here/build/orangesim" run "$here/experiments/ycb_per_arm.yaml" --out "$here/results/ycb_per_arm" \
  --jobs "$(nproc)" --resume
