#!/usr/bin/env bash
# Dataset generation and SGT speed on this machine: annotated images per minute and executed
# grasps per second (one process pinned to one core, then one process per core), and SGT images
# per second with the oracle. The figures in docs/RESULTS.md come from here.
# Usage: scripts/bench_dataset.sh [IMAGES] [SIZE]   (defaults: 48 images of 512 x 512)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
images="${1:-48}"
size="${2:-512}"
bin="$here/build/orangesim"
[ -x "$bin" ] || "$here/scripts/setup.sh" --no-install
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores"
echo "== one process on one core"
taskset -c 0 "$bin" dataset generate --out "$out/one" --images "$images" --size "$size" \
  --no-progress 2>&1 | grep -v '^\[I\]'
echo "== $(nproc) processes"
"$bin" dataset generate --out "$out/all" --images "$images" --size "$size" --jobs "$(nproc)" \
  --no-progress 2>&1 | grep -v '^\[I\]'
echo "== SGT, oracle, every image"
"$bin" sgt --dataset "$out/one" --oracle --split all --no-progress 2>&1 | tail -1
