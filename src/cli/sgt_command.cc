// cli: `orangesim sgt` — the simulated grasp test on a generated dataset: a model's best grasp,
// a prediction file's or the oracle's, executed in the simulator for each image.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "cli/commands.h"
#include "cli/options.h"
#include "core/error.h"
#include "core/units.h"
#include "dataset/sgt.h"
#include "grasp/evaluation.h"
#include "grasp/split.h"
#include "orange/model.h"
#include "proposers/orange_proposer.h"
#include "proposers/recorded.h"

namespace orangesim::cli {
namespace {

struct SgtArgs {
  DatasetFlags dataset;
  std::string model, predictions, split = "test", precision = "fp32", out;
  std::string root = defaultProjectRoot();
  bool oracle = false, no_progress = false, first_placeable = false, overwrite = false;
  int proposals = 1;
  int images = 500, threads = 0, jaw = 2;
  double jitter = 0, turn_deg = 0;
  std::uint64_t seed = 1;
  DecodeFlags decode;
};

// The proposer the flags name: the oracle, a prediction file, or a model (the shipped one when
// none is named); a model's training split is written to `split`.
std::unique_ptr<trial::GraspProposer> proposerOf(const SgtArgs& a, grasp::Dataset& dataset,
                                                 grasp::SplitOptions& split) {
  const int methods = int(!a.model.empty()) + int(!a.predictions.empty()) + int(a.oracle);
  if (methods > 1) throw Error("sgt: give at most one of --model, --predictions and --oracle");
  if (a.oracle) return std::make_unique<proposers::AnnotationProposer>(dataset);
  if (!a.predictions.empty())
    return std::make_unique<proposers::PredictionProposer>(grasp::readPredictions(a.predictions),
                                                           a.predictions);
  const std::string folder = methods == 0 ? modelFolderOrDefault("") : a.model;
  auto model = std::make_shared<orange::Model>(orange::Model::load(folder));
  a.decode.apply(model->card());
  split = model->card().trainingSplit();
  a.dataset.useDepth(dataset, model->card().input_depth);
  auto orange = std::make_unique<proposers::OrangeProposer>(model, folder, a.threads,
                                                            orange::parsePrecision(a.precision));
  if (a.proposals > 1) {
    grasp::PeakOptions peaks;
    peaks.per_bin = a.proposals;
    orange->keepPeaks(peaks);
  }
  return orange;
}

void runSgtCommand(const SgtArgs& a) {
  // Before any image is executed: sgt.jsonl of another run is not overwritten unless told.
  if (!a.out.empty()) prepareOut(a.out, a.overwrite);
  // The perfect depth for the oracle and prediction files, the model's own for a model.
  grasp::Dataset dataset = a.dataset.open();
  grasp::SplitOptions split;
  const std::unique_ptr<trial::GraspProposer> proposer = proposerOf(a, dataset, split);
  std::vector<int> indices;
  if (a.split == "all") {
    for (std::size_t i = 0; i < dataset.size(); ++i) indices.push_back(int(i));
  } else {
    indices = grasp::splitByObject(dataset, split).part(a.split);
  }
  if (a.images > 0 && indices.size() > std::size_t(a.images)) indices.resize(std::size_t(a.images));
  dataset::SgtOptions options;
  options.indices = indices;
  options.jaw_cm = a.jaw;
  options.jitter = a.jitter;
  options.turn = degreesToRadians(a.turn_deg);
  options.seed = a.seed;
  options.first_placeable = a.first_placeable;
  options.progress = !a.no_progress;
  const dataset::SgtSummary s = dataset::runSgt(dataset, a.root, options, *proposer);
  const std::string table = dataset::sgtTable(s, proposer->describe());
  std::cout << table
            << fmt::format("{} images of the {} split of {} in {:.1f} s ({:.1f} images/s)\n",
                           s.records.size(), a.split, a.dataset.folder, s.seconds,
                           double(s.records.size()) / std::max(1e-9, s.seconds));
  if (!a.out.empty()) dataset::writeSgtFiles(a.out, s, table);
}

}  // namespace

void addSgtCommand(CLI::App& app) {
  auto args = std::make_shared<SgtArgs>();
  CLI::App* sub = app.add_subcommand(
      "sgt", "Simulated grasp test: execute one grasp per image of a generated dataset");
  args->dataset.add(*sub);
  args->dataset.addDepth(*sub);
  sub->add_option("--model", args->model,
                  "a model folder: its best grasp per image (the default: models/default)")
      ->check(CLI::ExistingDirectory);
  sub->add_option("--predictions", args->predictions,
                  "Jacquard-format predictions (folder or list file): the first grasp per image");
  sub->add_flag("--oracle", args->oracle, "the first annotated grasp (the ceiling)");
  sub->add_option("--split", args->split,
                  "test, val, train (the model's training split; the default 0.8/0.1 otherwise) "
                  "or all")
      ->check(CLI::IsMember({"test", "val", "train", "all"}))
      ->capture_default_str();
  sub->add_option("--images", args->images, "at most this many images of the split (0: all)")
      ->capture_default_str();
  sub->add_option("--jaw", args->jaw, "pad width in cm the grasps are executed with")
      ->check(CLI::IsMember({1, 2, 3, 4, 6}))
      ->capture_default_str();
  sub->add_option("--threads", args->threads, "torch threads for the model (0: default)");
  sub->add_option("--precision", args->precision, "the model's arithmetic: fp32 or bf16")
      ->check(CLI::IsMember({"fp32", "bf16"}))
      ->capture_default_str();
  sub->add_option("--out", args->out, "also write sgt.jsonl (one line per image) and sgt.md here");
  addOverwriteFlag(*sub, args->overwrite);
  sub->add_option("--root", args->root, "project folder holding robots/");
  sub->add_option("--jitter", args->jitter,
                  "m each grasp is moved across the image (at its depth, a random direction) "
                  "before it is executed")
      ->check(CLI::Range(0.0, 0.05))
      ->capture_default_str();
  sub->add_option("--turn", args->turn_deg, "degrees each grasp is turned, either way")
      ->check(CLI::Range(0.0, 45.0))
      ->capture_default_str();
  sub->add_option("--seed", args->seed, "random seed of --jitter and --turn")
      ->capture_default_str();
  sub->add_flag(
      "--first-placeable", args->first_placeable,
      "execute the best-ranked proposal that can be placed on the depth (its centre seen, "
      "its pads reaching down the material) instead of the best whatever it is");
  sub->add_option("--proposals", args->proposals,
                  "ORANGE models: grasps each bin offers (its peaks, 10 px apart), for "
                  "--first-placeable")
      ->check(CLI::Range(1, 20))
      ->capture_default_str();
  sub->add_flag("--no-progress", args->no_progress, "no progress bar");
  args->decode.add(*sub);
  sub->callback([args] { runSgtCommand(*args); });
}

}  // namespace orangesim::cli
