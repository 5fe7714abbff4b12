#!/usr/bin/env bash
# The head camera's view of each of the five YCB objects on the table (docs/RESULTS.md and the
# README): renders experiments/render/*_view.yaml and copies a small RGB | depth preview of each
# to docs/images/. Usage: scripts/render_views.sh [out_dir]   (needs build/orangesim)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-$here/results/render}"
mkdir -p "$here/docs/images"
for f in "$here"/experiments/render/*_view.yaml; do
  name="$(basename "$f" _view.yaml)"
  "$here/build/orangesim" render "$f" --out "$out/$name" --preview 240 --overwrite
  cp "$out/$name/preview.png" "$here/docs/images/view_$name.png"
done
