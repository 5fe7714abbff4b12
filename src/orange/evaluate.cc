#include "orange/evaluate.h"

#include <chrono>
#include <optional>

#include <fmt/format.h>

#include "core/progress.h"
#include "orange/predictor.h"

namespace orangesim::orange {

ModelEvaluation evaluateModel(const Model& model, const grasp::Dataset& dataset,
                              const std::vector<int>& indices, const grasp::MatchOptions& match,
                              grasp::HitRule rule, int threads, bool progress) {
  const auto start = std::chrono::steady_clock::now();
  const Predictor predictor(model, threads);
  ModelEvaluation e;
  std::optional<ProgressBar> bar;
  if (progress) bar.emplace(indices.size(), "evaluating", "img");
  for (int i : indices) {
    const Prediction p = predictor.predict(dataset.depth(std::size_t(i)));
    ImageResult r;
    r.index = i;
    if (p.best) {
      r.best = p.best->rect;
      r.score = p.best->score;
      r.match = grasp::bestMatch(p.best->rect, dataset.grasps(std::size_t(i)), match);
    }
    e.accuracy.add(r.match.best_iou, rule);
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
