// cli: `orangesim ablation PLAN.yaml` — trains and scores a list of model variants on one dataset
// (orange/ablation.h), runs the simulated grasp test on each where the plan asks for it, and
// prints the table next to the paper's numbers.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <tuple>
#include <utility>

#include "cli/commands.h"
#include "cli/options.h"
#include "core/log.h"
#include "dataset/sgt.h"
#include "grasp/split.h"
#include "orange/ablation.h"
#include "orange/model.h"
#include "proposers/orange_proposer.h"
#include "proposers/recorded.h"

namespace orangesim::cli {
namespace {

namespace fs = std::filesystem;

// Whether `s` holds the images `indices` of `dataset`, in order.
bool recordsOf(const dataset::SgtSummary& s, const grasp::Dataset& dataset,
               const std::vector<int>& indices) {
  if (s.records.size() != indices.size()) return false;
  for (std::size_t k = 0; k < indices.size(); ++k)
    if (s.records[k].image != dataset.samples()[std::size_t(indices[k])].name) return false;
  return true;
}

// The success rate of `proposer` over `indices` of `dataset`, from OUT_DIR/sgt.jsonl when a run
// before left it for the same images, else run now and written there.
double sgtRate(const grasp::Dataset& dataset, const std::vector<int>& indices,
               const trial::GraspProposer& proposer, const std::string& out_dir, bool progress,
               double jitter = 0) {
  const std::string records = out_dir + "/sgt.jsonl";
  if (fs::exists(records)) {
    const dataset::SgtSummary s = dataset::readSgtRecords(records);
    if (recordsOf(s, dataset, indices)) {
      log().info("ablation: SGT of {} done already ({})", out_dir, records);
      return s.rate();
    }
  }
  dataset::SgtOptions o;
  o.indices = indices;
  o.progress = progress;
  o.jitter = jitter;
  const dataset::SgtSummary s = dataset::runSgt(dataset, defaultProjectRoot(), o, proposer);
  dataset::writeSgtFiles(out_dir, s, dataset::sgtTable(s, proposer.describe()));
  log().info("ablation: SGT of {}: {:.1f} % of {} images", out_dir, 100 * s.rate(),
             s.records.size());
  return s.rate();
}

// Each variant's SGT on the first plan.sgt_images images of its test split, and the oracle's
// (the annotations' first grasp, on the perfect depth; replayed, and moved 10 um) on the first
// variant's: the same images wherever the variants share their split, as the plan's usually do.
std::pair<double, double> addSgt(const orange::AblationPlan& plan,
                                 std::vector<orange::AblationRow>& rows, bool progress) {
  grasp::Dataset dataset = grasp::Dataset::open(plan.dataset);
  std::vector<int> first_test;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const orange::AblationVariant& v = plan.variants[i];
    auto model = std::make_shared<orange::Model>(orange::Model::load(v.train.out));
    dataset.useDepth(model->card().input_depth);
    std::vector<int> test = grasp::splitByObject(dataset, model->card().trainingSplit()).test;
    if (test.size() > std::size_t(plan.sgt_images)) test.resize(std::size_t(plan.sgt_images));
    if (i == 0) first_test = test;
    const proposers::OrangeProposer proposer(model, v.train.out, v.train.threads,
                                             orange::Precision::kFloat32);
    rows[i].sgt = sgtRate(dataset, test, proposer, v.train.out, progress);
  }
  dataset.useDepth(grasp::DepthSource::kPerfect);
  const proposers::AnnotationProposer oracle(dataset);
  return {sgtRate(dataset, first_test, oracle, plan.out + "/oracle", progress),
          sgtRate(dataset, first_test, oracle, plan.out + "/oracle_moved", progress, 1e-5)};
}

}  // namespace

void addAblationCommand(CLI::App& app) {
  struct Args {
    std::string plan;
    bool no_progress = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub =
      app.add_subcommand("ablation",
                         "Train and score a list of model variants (experiments/ablation.yaml, "
                         "experiments/model_comparison.yaml)");
  sub->add_option("plan", args->plan, "ablation plan (YAML)")->required()->check(CLI::ExistingFile);
  sub->add_flag("--no-progress", args->no_progress, "no progress bars");
  sub->callback([args] {
    const orange::AblationPlan plan = orange::loadAblationPlan(args->plan);
    std::vector<orange::AblationRow> rows = orange::runAblation(plan, !args->no_progress);
    std::optional<double> oracle, oracle_moved;
    if (plan.sgt_images > 0)
      std::tie(oracle, oracle_moved) = addSgt(plan, rows, !args->no_progress);
    const std::string table = orange::ablationTable(plan, rows, oracle, oracle_moved);
    std::ofstream(plan.out + "/table.md") << table;
    std::cout << table << "written to " << plan.out << "/table.md\n";
  });
}

}  // namespace orangesim::cli
