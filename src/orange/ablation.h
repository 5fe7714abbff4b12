// orange: the paper's ablation rerun (experiments/ablation.yaml), or any comparison of models
// (experiments/model_comparison.yaml): a list of variants — loss terms off, binary Q, largest
// jaw, N = 6, GG-CNN maps, another backbone or seed — each trained and scored on the same dataset
// and split, with the paper's figures beside ours; variants of one `group` (the same model,
// other seeds) are also summarised as a mean and spread. Resumable: each finished variant is one
// line of OUT/results.jsonl and is not run again; an interrupted training goes on from its
// checkpoint.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "orange/trainer.h"

namespace orangesim::orange {

struct AblationVariant {
  std::string name;
  std::string group;               // variants that differ only in their seed; the name if none
  TrainOptions train;              // out = OUT/<name>
  std::optional<double> paper_25;  // the paper's IoU 0.25 accuracy (%), where it gives one
  std::optional<double> paper_30;
};

struct AblationPlan {
  std::string dataset;
  std::string out;
  std::string paper_note;  // which network the paper's figures are for
  // Images of the test split each variant's best grasp is executed on in the simulated grasp
  // test (dataset/sgt.h), with the annotations' own first grasp (the oracle) beside them; 0:
  // none. Run by the caller (orangesim ablation), which knows the simulator.
  int sgt_images = 0;
  std::vector<AblationVariant> variants;
};

// Reads the plan; `base` keys apply to every variant and each variant may override them. Paths
// are taken relative to the working directory. Throws Error naming file, line and key.
AblationPlan loadAblationPlan(const std::string& path);

struct AblationRow {
  std::string name, group;
  std::array<double, 3> test_accuracy{};  // IoU 0.25 / 0.30 / 0.50 on the test split
  int test_images = 0;
  int best_epoch = -1;
  double best_val_loss = 0;
  std::optional<double> paper_25, paper_30;
  std::optional<double> sgt;  // the simulated grasp test's success rate, where it was run
};

// Runs what is not done yet and returns every variant's row, in plan order. Writes
// OUT/results.jsonl as it goes; the caller writes the table (ablationTable), once the SGT's
// column is in the rows where the plan asks for it.
std::vector<AblationRow> runAblation(const AblationPlan& plan, bool progress = true);

// The Markdown table of the rows (ours and the paper's; the SGT's where run, with the oracle's
// rate `sgt_oracle`), then one line per group of more than one variant: mean and standard
// deviation over its seeds.
// `sgt_oracle_moved`: the oracle's grasps moved 10 um before they are executed, the fair ceiling
// (the exact replay repeats the very trial that made each label: docs/RESULTS.md, "Grasps that
// hold twice").
std::string ablationTable(const AblationPlan& plan, const std::vector<AblationRow>& rows,
                          std::optional<double> sgt_oracle = std::nullopt,
                          std::optional<double> sgt_oracle_moved = std::nullopt);

}  // namespace orangesim::orange
