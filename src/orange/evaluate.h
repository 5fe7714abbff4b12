// orange: a model scored on images of a dataset with the Jacquard/Cornell rule (grasp/metric.h):
// the best grasp of each image against all of its annotations, IoU 0.25 / 0.30 / 0.50.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "grasp/dataset.h"
#include "grasp/metric.h"
#include "orange/model.h"
#include "orange/predictor.h"

namespace orangesim::orange {

struct ImageResult {
  int index = 0;                         // in the dataset
  std::optional<grasp::GraspRect> best;  // image pixels; empty when no grasp was found
  double score = 0;                      // the decoder's quality at the grasp
  grasp::Match match;
};

struct ModelEvaluation {
  grasp::Accuracy accuracy;         // over the images with annotations
  long unannotated = 0;             // images without any annotation: predicted, not scored
  std::vector<ImageResult> images;  // in the order of `indices`
  double seconds = 0;
};

struct EvaluateOptions {
  grasp::MatchOptions match;
  grasp::HitRule rule = grasp::HitRule::kStrict;
  int threads = 0;  // as Predictor's
  Precision precision = Precision::kFloat32;
  bool progress = true;
};

// Throws orangesim::Error for unreadable images.
ModelEvaluation evaluateModel(const Model& model, const grasp::Dataset& dataset,
                              const std::vector<int>& indices, const EvaluateOptions& options = {});

}  // namespace orangesim::orange
