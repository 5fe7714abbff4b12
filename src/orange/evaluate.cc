#include "orange/evaluate.h"

#include <chrono>
#include <optional>

#include <fmt/format.h>

#include "core/progress.h"

namespace orangesim::orange {

ModelEvaluation evaluateModel(const Model& model, const grasp::Dataset& dataset,
                              const std::vector<int>& indices, const EvaluateOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const Predictor predictor(model, o.threads, o.precision);
  ModelEvaluation e;
  std::optional<ProgressBar> bar;
  if (o.progress) bar.emplace(indices.size(), "evaluating", "img");
  for (int i : indices) {
    const Prediction p = predictor.predict(dataset.depth(std::size_t(i)));
    ImageResult r;
    r.index = i;
    if (p.best) {
      r.best = p.best->rect;
      r.score = p.best->score;
      r.match = grasp::bestMatch(p.best->rect, dataset.grasps(std::size_t(i)), o.match);
    }
    e.accuracy.add(r.match.best_iou, o.rule);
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
