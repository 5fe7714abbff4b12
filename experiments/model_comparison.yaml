# Which network and how many orientation bins, on the dense simulated training set (issue 20,
# item 3): every variant trained with one budget on one object-wise split, scored on its test
# split by IoU 0.25 and by the simulated grasp test (each image's best grasp executed as the
# annotations were, sgt_images of them, the annotations' own first grasp beside them):
#   build/orangesim ablation experiments/model_comparison.yaml
# Resumable: finished variants are kept in OUT/results.jsonl, a variant's SGT in OUT/<name>/sgt.jsonl,
# an interrupted training goes on from its checkpoint. The dataset is the long job of
# docs/RESULTS.md ("The dense set"), made outside the repository:
#   build/orangesim dataset generate --out ~/.cache/orangesim/datasets/dense --images 10000
#     --views 4 --scene-views 4 --jaws 2 --centers 48 --size 320 --fov 35 --max-tilt 50
#     --upright 0.5 --table 0.5 --approach level --seed 1 --jobs 2 --resume
# Paths are relative to the working directory: run from the repository root with the set linked
# in (ln -s ~/.cache/orangesim/datasets/dense results/datasets/dense).
# The budget: 4 epochs of the set's ~8,000 training images (32,000 image-steps, more than the
# 24,000 of the 800-image run that reached 76.5 % held-out IoU, docs/RESULTS.md session 10).
# Measured training rates at 160 px on this project's 2-core AVX2 machine, 2 threads, nothing
# beside: GG-CNN2 18.8 images/s, U-Net 16 12.9, U-Net 32 4.2, so stage 1 takes about 28 min a
# GG-CNN2 variant, 41 min for U-Net 16 and 2.1 h for U-Net 32: about 5.6 h in all (12 epochs
# would take 17 h). The SGT of 1,000 test images takes under 2 minutes a variant and separates
# rates 3 points apart (one standard deviation is 1.5 points there).
# Stage 1 is the list below; stage 2 repeats the winner over seeds 2 and 3 as the GG-CNN maps
# baseline is repeated here (a variant `<winner>_s2: {..., group: <winner>, seed: 2}`).
dataset: results/datasets/dense
out: results/model_comparison
sgt_images: 1000
paper_note: "the paper's figures are for its U-Net on Jacquard"
base:
  backbone: ggcnn2
  bins: 3
  size: 160
  extent: 0.24      # m: the crop by metres that carries a model to another camera
  depth: stereo     # the head camera's sensor, as the robot sees
  masked_geometry: true  # angle and opening scored on grasp pixels (RESULTS, session 9: SGT 19 -> 34 %)
  epochs: 4
  batch: 8
  lr: 0.002
  schedule: plateau
  precision: fp32  # bf16 only where the CPU has it (AVX-512): on AVX2 it runs emulated
  threads: 2
  seed: 1
variants:
  ggcnn2_n3: {group: ggcnn2_n3, paper_iou_25: 88.9}
  ggcnn2_n1: {bins: 1}
  ggcnn2_n6: {bins: 6}
  unet16_n3: {backbone: unet, unet_width: 16}
  unet32_n3: {backbone: unet, unet_width: 32}
  ggcnn_maps: {maps: ggcnn, group: ggcnn_maps}
  ggcnn_maps_s2: {maps: ggcnn, group: ggcnn_maps, seed: 2}
  ggcnn_maps_s3: {maps: ggcnn, group: ggcnn_maps, seed: 3}
