// proposers: the ORANGE model behind the trial's perception seam (trial/perception.h). A model
// with ORANGE heads proposes the best grasp of each orientation bin (final quality Q * Gamma * O
// at its peak), and each bin's next peaks where asked (keepPeaks); one with GG-CNN heads its
// filtered peak; both with the model's own crop and decoding, in the view's pixels. The model runs
// on the depth alone (orange/ knows nothing of cameras); the view's camera is for methods that need
// it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "orange/model.h"
#include "orange/precision.h"
#include "orange/predictor.h"
#include "trial/perception.h"

namespace orangesim::proposers {

class OrangeProposer : public trial::GraspProposer {
 public:
  // `threads` > 0 sets torch's intra-op threads (process-wide); 0 keeps torch's default.
  OrangeProposer(std::shared_ptr<const orange::Model> model, std::string folder, int threads = 0,
                 orange::Precision precision = orange::Precision::kFloat32);
  // The model in `folder` (a model card and its weights); throws Error for a bad folder.
  static std::unique_ptr<OrangeProposer> load(const std::string& folder, int threads = 0);

  // ORANGE heads: each bin's best grasp, then each bin's next peaks (keepPeaks).
  std::vector<grasp::DecodedGrasp> propose(const trial::DepthView& view) const override;
  std::string describe() const override { return "model " + folder_; }
  // Which grasps each bin offers (orange::Predictor::keepPeaks); throws Error for none.
  void keepPeaks(const grasp::PeakOptions& peaks);

  const orange::Model& model() const { return *model_; }

 private:
  std::shared_ptr<const orange::Model> model_;
  std::string folder_;
  std::unique_ptr<orange::Predictor> predictor_;
};

// The robot experiment's proposer: the ORANGE model in `folder` offering `peaks` of each bin, on
// one thread (the worker processes are the parallelism). Throws Error for a bad folder or a
// model without ORANGE heads (no bins to offer).
std::unique_ptr<OrangeProposer> loadPerBinProposer(const std::string& folder,
                                                   const grasp::PeakOptions& peaks);

}  // namespace orangesim::proposers
