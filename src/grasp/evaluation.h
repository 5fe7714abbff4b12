// grasp: scoring grasps predicted by any method against a dataset's annotations with the
// Jacquard/Cornell rule; predictions come as Jacquard files or one "name x;y;theta;opening;jaw"
// list.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "grasp/dataset.h"
#include "grasp/metric.h"

namespace orangesim::grasp {

// Predicted grasps by image name (the file stem before _grasps.txt), in image pixels, best first.
struct Predictions {
  std::map<std::string, std::vector<GraspRect>> by_image;
};

// A directory: every *_grasps.txt below it (Jacquard format, one file per image). A file: one
// line per grasp, "image_name x;y;theta;opening;jaw". Throws Error naming file and line.
Predictions readPredictions(const std::string& path);

struct ImageEvaluation {
  std::string image;
  bool predicted = false;  // false: no prediction for this image (scored as a miss)
  Match match;
};

struct EvaluationResult {
  std::vector<ImageEvaluation> images;  // dataset order
  Accuracy accuracy;                    // IoU 0.25 / 0.30 / 0.50
  long hits_at_custom = 0;              // at the user's threshold
  std::size_t missing = 0;              // dataset images without a prediction
  std::vector<std::string> unknown;     // predicted image names not in the dataset
  std::size_t extra = 0;                // grasps beyond the first of an image (not scored)
};

// Scores the first (best) predicted grasp of every image of the dataset.
EvaluationResult evaluatePredictions(const Dataset& dataset, const Predictions& predictions,
                                     const MatchOptions& match, HitRule rule,
                                     double custom_threshold);

// CSV with columns image,best_iou,angle_diff_deg (angle to the matched ground truth, or to the
// closest one when none is within the angle limit; empty when there is no prediction).
std::string perImageCsv(const EvaluationResult& r);

}  // namespace orangesim::grasp
