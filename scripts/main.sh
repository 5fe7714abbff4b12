#!/usr/bin/env bash
# Set-up (Debian packages + build) and the main job. For now: the map-reconstruction
# experiment on a 1,000-image sample dataset generated here (the paper's Table I);
# results go to results/maps/. Later the per-arm YCB robot experiment replaces it.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/setup.sh"
bin="$here/build/orangesim"
data="$here/results/sample_dataset"
if [ ! -f "$data/.complete" ]; then
  rm -rf "$data"
  "$bin" dataset synth --out "$data" --images 1000 --seed 1
  touch "$data/.complete"
fi
"$bin" maps --dataset "$data" --size 320 --bins 3 --out "$here/results/maps"
