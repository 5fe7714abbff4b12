#!/usr/bin/env bash
# Reproduces the shipped default model, models/default: generates the simulated training set
# (results/datasets/sim2400, resumable: rerun the script after a stop and it continues), trains
# GG-CNN2 with ORANGE maps on it, and copies the result to models/default. With --baseline it
# also trains the same backbone on GG-CNN maps with the same data and budget (the comparison in
# docs/RESULTS.md), into results/training/default_ggcnn_maps. Two cores: about 75 min of
# generation and 20 min of training (docs/RESULTS.md has the measured times).
# Usage: scripts/train-default-model.sh [--baseline] [--no-install]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
baseline=0
setup_args=()
for arg in "$@"; do
  case "$arg" in
    --baseline) baseline=1 ;;
    --no-install) setup_args+=(--no-install) ;;
    *) echo "usage: $0 [--baseline] [--no-install]" >&2; exit 2 ;;
  esac
done
"$here/scripts/setup.sh" "${setup_args[@]}"
bin="$here/build/orangesim"
data="$here/results/datasets/sim2400"
jobs="$(nproc)"

# The dataset: 1,200 objects of the 12 families, two views each, cameras tilted up to 40 deg
# (the robot's head camera sees the table at about that angle).
# These options are recorded in generation.json; --resume insists on the same ones.
gen=(dataset generate --out "$data" --images 2400 --size 320 --fov 35 --max-tilt 40
  --centers 12 --seed 1 --jobs "$jobs")
if [ -f "$data/generation.json" ]; then gen+=(--resume); fi
"$bin" "${gen[@]}"

# The five YCB objects, never trained on: an extra test set.
ycb="$here/results/datasets/ycb100"
ycb_gen=(dataset generate --out "$ycb" --objects ycb --images 100 --views 20 --size 320
  --fov 35 --max-tilt 40 --centers 12 --seed 2 --jobs "$jobs")
if [ -f "$ycb/generation.json" ]; then ycb_gen+=(--resume); fi
"$bin" "${ycb_gen[@]}"

# The network sees the centred 160 px of each 320 px view at their own resolution: the object
# fills it as in Jacquard's images. (Doubled to 320 px, or the whole view, it learned nothing in
# 15 epochs: GG-CNN2's receptive field is fixed in pixels; docs/RESULTS.md, "First trainings".)
# 100 map pixels stand for W = 1: the widest annotated opening is 102 px. Same budget for both
# map kinds: 30 epochs at most (the plateau schedule may stop earlier), batch 8, bf16 arithmetic
# (weights and Adam stay FP32), seed 1, object-wise 0.8/0.1/0.1 split, one thread each (the
# thread count changes the order of sums, so it is part of what the seed reproduces); with
# --baseline the two trainings share the cores. --masked-geometry (not in the paper) scores the
# angle and opening on grasp pixels only: with the paper's all-pixel mean the sparse labels
# pulled the predicted openings short, and the pads of 70 % of the simulated test grasps landed
# on the object (docs/RESULTS.md, "The default model").
epochs=30
train=(train --dataset "$data" --backbone ggcnn2 --bins 3 --size 160 --crop 160 --width-scale 100
  --masked-geometry --epochs "$epochs" --batch 8 --precision bf16 --seed 1 --threads 1)
# Trains MAPS into OUT, going on from a checkpoint, and doing nothing when it is over.
source "$here/scripts/train_resumable.sh"
train_maps() { train_resumable "$epochs" "$2" "$bin" "${train[@]}" --maps "$1"; }
trained="$here/results/training/default_orange_maps"
if [ "$baseline" = 1 ]; then
  train_maps ggcnn "$here/results/training/default_ggcnn_maps" &
  baseline_job=$!
fi
train_maps orange "$trained"
rm -rf "$here/models/default.new"
mkdir -p "$here/models/default.new"
cp "$trained/card.json" "$trained/model.pt" "$trained/train_log.jsonl" "$here/models/default.new/"
rm -rf "$here/models/default"
mv "$here/models/default.new" "$here/models/default"
echo "models/default: $(sed -n 's/.*"val_iou_0.25": *\([0-9.]*\).*/val IoU@0.25 \1/p' \
  "$here/models/default/card.json")"

if [ "$baseline" = 1 ]; then wait "$baseline_job"; fi
