#!/usr/bin/env bash
# The robot-view model of docs/RESULTS.md ("The robot experiment"): generates a training set seen
# as the robot's head camera sees the table (results/datasets/robot2000, resumable: rerun the
# script after a stop and it continues) and trains GG-CNN2 with ORANGE maps on it with the default
# model's recipe, into results/training/robot_view. In the robot experiment it did no better than
# models/default, so the experiment runs the default; compare them with
#   build/orangesim run experiments/ycb_per_arm.yaml --model results/training/robot_view
# Two cores: 50 min of generation and 8 min of training.
# Usage: scripts/train-robot-view-model.sh [--no-install]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
setup_args=()
for arg in "$@"; do
  case "$arg" in
    --no-install) setup_args+=(--no-install) ;;
    *) echo "usage: $0 [--no-install]" >&2; exit 2 ;;
  esac
done
"$here/scripts/setup.sh" "${setup_args[@]}"
bin="$here/build/orangesim"
data="$here/results/datasets/robot2000"

# 1,000 objects of the 12 families, two views each. Three in four stand upright as made (the
# robot's table holds standing objects), the rest are dropped as in the default model's set. The
# camera looks down 30-50 deg from 0.5-0.8 m: the head sees the table at about 45 deg from
# 0.55-0.75 m. 24 grasp centres per image (the default set has 12) and the 2 cm jaw only: denser
# labels for the same generation time. Recorded in generation.json; --resume insists on them.
gen=(dataset generate --out "$data" --images 2000 --size 320 --fov 35 --min-tilt 30
  --max-tilt 50 --distance 0.5,0.8 --upright 0.75 --centers 24 --jaws 2 --seed 3
  --jobs "$(nproc)")
if [ -f "$data/generation.json" ]; then gen+=(--resume); fi
"$bin" "${gen[@]}"

# The default model's recipe (scripts/train-default-model.sh explains each choice), two threads
# (the thread count orders the sums, so it is part of what the seed reproduces).
epochs=30
out="$here/results/training/robot_view"
train=(train --dataset "$data" --backbone ggcnn2 --bins 3 --size 160 --crop 160 --width-scale 100
  --masked-geometry --epochs "$epochs" --batch 8 --precision bf16 --seed 1 --threads 2
  --maps orange)
source "$here/scripts/train_resumable.sh"
train_resumable "$epochs" "$out" "$bin" "${train[@]}"
echo "$out: $(sed -n 's/.*"val_iou_0.25": *\([0-9.]*\).*/val IoU@0.25 \1/p' "$out/card.json")"
