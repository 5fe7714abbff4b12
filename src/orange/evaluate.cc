#include "orange/evaluate.h"

#include <chrono>
#include <optional>

#include <fmt/format.h>

#include "core/error.h"
#include "core/progress.h"

namespace orangesim::orange {

namespace {

// The best match of a prediction's grasp; the raster IoU counts pixels in the network's map, as
// the reference code does (the exact IoU does not depend on the scale).
grasp::Match scoreInView(const Prediction& p, const std::vector<grasp::GraspRect>& truth,
                         const grasp::MatchOptions& match) {
  if (match.iou != grasp::IouMethod::kRaster) return grasp::bestMatch(p.best->rect, truth, match);
  std::vector<grasp::GraspRect> in_map;
  in_map.reserve(truth.size());
  for (const grasp::GraspRect& g : truth) in_map.push_back(p.view.toMap(g));
  return grasp::bestMatch(p.view.toMap(p.best->rect), in_map, match);
}

}  // namespace

ModelEvaluation evaluateModel(const Model& model, const grasp::Dataset& dataset,
                              const std::vector<int>& indices, const EvaluateOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const Predictor predictor(model, o.threads, o.precision);
  ModelEvaluation e;
  std::optional<ProgressBar> bar;
  if (o.progress) bar.emplace(indices.size(), "evaluating", "img");
  for (int i : indices) {
    // A metric model needs each image's focal length (its scene file or the set's camera.json).
    const double fx = model.card().input_extent > 0 ? dataset.focalLength(std::size_t(i)) : 0;
    Prediction p;
    try {
      p = predictor.predict(dataset.depth(std::size_t(i)), -1, fx);
    } catch (const Error& e) {  // the image's name, which the predictor does not know
      throw aboutFile(dataset.depthFile(std::size_t(i)), e);
    }
    ImageResult r;
    r.index = i;
    const std::vector<grasp::GraspRect>& truth = dataset.grasps(std::size_t(i));
    if (p.best) {
      r.best = p.best->rect;
      r.score = p.best->score;
      r.match = scoreInView(p, truth, o.match);
    }
    // An image without annotations cannot be scored (a simulated view where no grasp held).
    if (truth.empty()) {
      ++e.unannotated;
    } else {
      e.accuracy.add(r.match.best_iou, o.rule);
    }
    e.images.push_back(r);
    if (bar) {
      bar->setStatus(fmt::format("IoU>0.25 {:.1f} %", 100 * e.accuracy.fraction(0)));
      bar->advance();
    }
  }
  e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return e;
}

}  // namespace orangesim::orange
