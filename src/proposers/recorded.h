// proposers: grasps that were decided before the view was seen, behind the trial's perception
// seam (trial/perception.h): a dataset's annotations (the oracle), a prediction file's (another
// method's output), and a scripted function of the view (tests and scripted scenarios).
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "grasp/dataset.h"
#include "grasp/evaluation.h"
#include "trial/perception.h"

namespace orangesim::proposers {

// The oracle: the first annotated grasp of the dataset image the view is named after (every
// annotation of a generated dataset was executed successfully); nothing for a view of another
// name. The dataset must outlive the proposer.
class AnnotationProposer : public trial::GraspProposer {
 public:
  explicit AnnotationProposer(const grasp::Dataset& dataset);
  std::vector<grasp::DecodedGrasp> propose(const trial::DepthView& view) const override;
  std::string describe() const override { return "oracle (first annotated grasp)"; }

 private:
  const grasp::Dataset& dataset_;
  std::map<std::string, std::size_t> index_;  // sample name -> index (the first of a name)
};

// The first grasp a prediction file (grasp/evaluation.h formats) gives for the view's name.
class PredictionProposer : public trial::GraspProposer {
 public:
  PredictionProposer(grasp::Predictions predictions, std::string source);
  std::vector<grasp::DecodedGrasp> propose(const trial::DepthView& view) const override;
  std::string describe() const override { return "predictions " + source_; }

 private:
  grasp::Predictions predictions_;
  std::string source_;
};

// Whatever a function of the view returns.
class ScriptedProposer : public trial::GraspProposer {
 public:
  using Script = std::function<std::vector<grasp::DecodedGrasp>(const trial::DepthView&)>;
  ScriptedProposer(Script script, std::string description);
  std::vector<grasp::DecodedGrasp> propose(const trial::DepthView& view) const override;
  std::string describe() const override { return description_; }

 private:
  Script script_;
  std::string description_;
};

}  // namespace orangesim::proposers
