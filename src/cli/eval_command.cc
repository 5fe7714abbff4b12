// cli: `orangesim eval` — scores grasps against a dataset with the Jacquard/Cornell rule: those
// of a model (run on a split of the dataset) or predictions of any method in Jacquard format.
#include <filesystem>
#include <iostream>
#include <memory>
#include <numeric>

#include <fmt/format.h>

#include "cli/commands.h"
#include "cli/options.h"
#include "core/error.h"
#include "core/log.h"
#include "core/table.h"
#include "grasp/evaluation.h"
#include "grasp/jacquard.h"
#include "grasp/split.h"
#include "orange/evaluate.h"

namespace orangesim::cli {
namespace {

struct EvalArgs {
  DatasetFlags dataset;
  std::string predictions;
  std::string model;
  std::string split = "test";
  std::string write_predictions;
  int threads = 0;
  std::string precision = "fp32";
  bool no_progress = false, overwrite = false;
  std::string per_image;
  double iou = 0.25;
  MetricFlags metric;
  DecodeFlags decode;
};

// Accuracy at the standard thresholds, and at the user's when it is another.
Table accuracyTable(const grasp::Accuracy& accuracy, double custom_iou, long custom_hits) {
  Table t{{"IoU threshold", "accuracy (%)", "hits"}, {}};
  for (std::size_t i = 0; i < grasp::Accuracy::kThresholds.size(); ++i) {
    t.rows.push_back({fmt::format("{:.2f}", grasp::Accuracy::kThresholds[i]),
                      fmt::format("{:.2f}", 100.0 * accuracy.fraction(i)),
                      std::to_string(accuracy.hits[i])});
  }
  bool standard = false;
  for (double x : grasp::Accuracy::kThresholds) standard |= std::abs(x - custom_iou) < 1e-12;
  if (!standard) {
    t.rows.push_back({fmt::format("{:.2f}", custom_iou),
                      fmt::format("{:.2f}", 100.0 * double(custom_hits) / double(accuracy.images)),
                      std::to_string(custom_hits)});
  }
  return t;
}

void runModelEval(const EvalArgs& a) {
  const std::string model_folder = modelFolderOrDefault(a.model);
  orange::Model model = orange::Model::load(model_folder);
  a.decode.apply(model.card());
  const grasp::Dataset dataset = a.dataset.open(model.card().input_depth);
  // "all" needs no split (a dataset of other objects than the training set's, say).
  std::vector<int> indices(dataset.size());
  std::iota(indices.begin(), indices.end(), 0);
  if (a.split != "all")
    indices = grasp::splitByObject(dataset, model.card().trainingSplit()).part(a.split);
  orange::EvaluateOptions options;
  options.match = a.metric.matchOptions();
  options.rule = a.metric.hitRule();
  options.threads = a.threads;
  options.precision = orange::parsePrecision(a.precision);
  options.progress = !a.no_progress;
  // Where the predictions go is checked before any image is scored.
  if (!a.write_predictions.empty()) prepareOut(a.write_predictions, a.overwrite);
  const orange::ModelEvaluation e = orange::evaluateModel(model, dataset, indices, options);
  if (e.accuracy.images == 0)
    throw Error(fmt::format("{}: no annotated image in the {} split to score ({} without grasps)",
                            a.dataset.folder, a.split, e.unannotated));
  long custom_hits = 0;
  for (const orange::ImageResult& r : e.images)
    custom_hits += grasp::isHit(r.match.best_iou, a.iou, a.metric.hitRule()) ? 1 : 0;
  std::cout << accuracyTable(e.accuracy, a.iou, custom_hits).toText()
            << fmt::format(
                   "{}: {} images of the {} split of {} ({:.1f} images/s); angle within "
                   "30 deg of any ground truth, IoU {}\n",
                   model_folder, e.accuracy.images, a.split, a.dataset.folder,
                   double(e.images.size()) / std::max(e.seconds, 1e-9), a.metric.hit);
  if (e.unannotated > 0)
    std::cout << e.unannotated << " images of the split have no annotation and are not scored\n";
  if (!a.write_predictions.empty()) {
    std::filesystem::create_directories(a.write_predictions);
    for (const orange::ImageResult& r : e.images) {
      const grasp::Sample& s = dataset.samples()[std::size_t(r.index)];
      std::vector<grasp::GraspRect> best;
      if (r.best) best.push_back(*r.best);
      grasp::writeJacquardGrasps(a.write_predictions + "/" + s.name + "_grasps.txt", best);
    }
    std::cout << "wrote " << e.images.size() << " prediction files (Jacquard format) to "
              << a.write_predictions << "\n";
  }
}

void runEval(const EvalArgs& a) {
  if (!a.predictions.empty() && !a.model.empty())
    throw Error("eval: give either --model (to run a model) or --predictions (to score files)");
  if (a.predictions.empty()) return runModelEval(a);  // the shipped model without --model
  const grasp::Dataset dataset = a.dataset.open();
  const grasp::Predictions predictions = grasp::readPredictions(a.predictions);
  const auto r = grasp::evaluatePredictions(dataset, predictions, a.metric.matchOptions(),
                                            a.metric.hitRule(), a.iou);
  if (r.accuracy.images == 0)
    throw Error(a.dataset.folder + ": no annotated image to score the predictions against");
  if (r.missing == std::size_t(r.accuracy.images))
    throw Error(fmt::format(
        "{}: none of its {} images has a prediction in {}{}", a.dataset.folder, r.accuracy.images,
        a.predictions, r.unknown.empty() ? "" : " (first predicted: " + r.unknown.front() + ")"));
  std::cout << accuracyTable(r.accuracy, a.iou, r.hits_at_custom).toText()
            << fmt::format("{} images; angle within 30 deg of any ground truth, IoU {}\n",
                           r.accuracy.images, a.metric.hit);
  if (r.missing > 0)
    log().warn("{} dataset images have no prediction (scored as misses)", r.missing);
  if (!r.unknown.empty()) {
    log().warn("{} predicted images are not in the dataset (first: {})", r.unknown.size(),
               r.unknown.front());
  }
  if (r.extra > 0) log().info("{} grasps after the first of their image were not scored", r.extra);
  if (!a.per_image.empty()) {
    writeTextFile(a.per_image, grasp::perImageCsv(r));
    std::cout << "wrote " << a.per_image << "\n";
  }
}

}  // namespace

void addEvalCommand(CLI::App& app) {
  auto args = std::make_shared<EvalArgs>();
  CLI::App* sub = app.add_subcommand("eval",
                                     "Score a model's or any predicted grasps against a dataset "
                                     "(IoU 0.25/0.30/0.50)");
  args->dataset.add(*sub);
  args->dataset.addDepth(*sub);
  sub->add_option("--model", args->model,
                  "a model folder: run it on --split of the dataset (the default without "
                  "--predictions: models/default)")
      ->check(CLI::ExistingDirectory);
  sub->add_option("--split", args->split,
                  "with --model: test, val, train (the model's own object-wise split) or all")
      ->check(CLI::IsMember({"test", "val", "train", "all"}))
      ->capture_default_str();
  sub->add_option("--write-predictions", args->write_predictions,
                  "with --model: write each image's best grasp here (<image>_grasps.txt); a "
                  "folder that holds anything is refused unless --overwrite");
  sub->add_flag("--overwrite", args->overwrite, "with --write-predictions: empty its folder first");
  sub->add_option("--threads", args->threads, "with --model: torch threads (0: default)");
  sub->add_option("--precision", args->precision, "with --model: fp32 or bf16 arithmetic")
      ->check(CLI::IsMember({"fp32", "bf16"}))
      ->capture_default_str();
  sub->add_flag("--no-progress", args->no_progress, "no progress bar");
  sub->add_option(
         "--predictions", args->predictions,
         "folder of <image>_grasps.txt files, or one file of 'image_name x;y;theta;opening;jaw' "
         "lines; the first grasp of an image is its prediction")
      ->check(CLI::ExistingPath);
  sub->add_option("--iou", args->iou, "an extra IoU threshold to report")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  sub->add_option("--per-image", args->per_image, "write image,best_iou,angle_diff_deg CSV here");
  args->metric.add(*sub);
  args->decode.add(*sub);
  sub->callback([args] { runEval(*args); });
}

}  // namespace orangesim::cli
