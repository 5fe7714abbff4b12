# The paper's ablation (ORANGE.md "Paper figures"), rerun on one dataset with one budget:
#   build/orangesim ablation experiments/ablation.yaml
# Each variant trains into out/<name> and is scored on the test split of the same object-wise
# split; finished variants are kept in out/results.jsonl and not run again (rerun to resume).
# The paper's rows are for its U-Net at width 64 on Jacquard; the default here is GG-CNN2 on the
# analytic sample dataset, sized for a 2-core CPU (about 5 minutes per variant, 50 minutes in all).
dataset: results/sample_dataset
out: results/ablation
paper_note: "paper figures: U-Net (width 64) on Jacquard; ours: GG-CNN2 on the sample dataset"
base:
  backbone: ggcnn2
  size: 320
  epochs: 6
  threads: 2
  seed: 1
variants:
  full: {paper_iou_25: 94.71, paper_iou_30: 92.65}
  regression_only: {orientation: false, graspability: false, attention: false}
  no_graspability: {graspability: false, paper_iou_25: 92.34}
  no_bin_classification: {orientation: false}
  no_attention: {attention: false, paper_iou_25: 93.36}
  binary_q: {soft_quality: false, paper_iou_25: 91.75}
  max_jaw: {jaw: largest, paper_iou_25: 94.11}
  bins_6: {bins: 6, paper_iou_25: 91.51, paper_iou_30: 89.07}
  ggcnn_maps: {maps: ggcnn, paper_iou_25: 89.85, paper_iou_30: 88.13}
