// cli: `orangesim eval` — scores predicted grasps (any method, Jacquard format) against a
// dataset with the Jacquard/Cornell rule.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "cli/commands.h"
#include "cli/options.h"
#include "core/log.h"
#include "core/table.h"
#include "grasp/evaluation.h"

namespace orangesim::cli {
namespace {

struct EvalArgs {
  DatasetFlags dataset;
  std::string predictions;
  std::string per_image;
  double iou = 0.25;
  MetricFlags metric;
};

void runEval(const EvalArgs& a) {
  const grasp::Dataset dataset = a.dataset.open();
  const grasp::Predictions predictions = grasp::readPredictions(a.predictions);
  const auto r = grasp::evaluatePredictions(dataset, predictions, a.metric.matchOptions(),
                                            a.metric.hitRule(), a.iou);
  Table t{{"IoU threshold", "accuracy (%)", "hits"}, {}};
  for (std::size_t i = 0; i < grasp::Accuracy::kThresholds.size(); ++i) {
    t.rows.push_back({fmt::format("{:.2f}", grasp::Accuracy::kThresholds[i]),
                      fmt::format("{:.2f}", 100.0 * r.accuracy.fraction(i)),
                      std::to_string(r.accuracy.hits[i])});
  }
  bool standard = false;
  for (double x : grasp::Accuracy::kThresholds) standard |= std::abs(x - a.iou) < 1e-12;
  if (!standard) {
    t.rows.push_back(
        {fmt::format("{:.2f}", a.iou),
         fmt::format("{:.2f}", 100.0 * double(r.hits_at_custom) / double(r.accuracy.images)),
         std::to_string(r.hits_at_custom)});
  }
  std::cout << t.toText()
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
  CLI::App* sub =
      app.add_subcommand("eval", "Score predicted grasps against a dataset (IoU 0.25/0.30/0.50)");
  args->dataset.add(*sub);
  sub->add_option(
         "--predictions", args->predictions,
         "folder of <image>_grasps.txt files, or one file of 'image_name x;y;theta;opening;jaw' "
         "lines; the first grasp of an image is its prediction")
      ->required()
      ->check(CLI::ExistingPath);
  sub->add_option("--iou", args->iou, "an extra IoU threshold to report")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  sub->add_option("--per-image", args->per_image, "write image,best_iou,angle_diff_deg CSV here");
  args->metric.add(*sub);
  sub->callback([args] { runEval(*args); });
}

}  // namespace orangesim::cli
