// orange: one depth image in, grasps out (ORANGE.md "Inference"). The depth is prepared as the
// network takes it, the network runs in inference mode, and its maps are decoded: for ORANGE
// heads the final quality Q * sigma(Gamma) * sigma(O) per bin, the best grasp overall and the best
// of each bin; for GG-CNN heads the baseline's filtered peak. Grasps are in camera image pixels.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "grasp/decode.h"
#include "grasp/maps.h"
#include "grasp/view.h"
#include "orange/model.h"
#include "orange/precision.h"

namespace orangesim::orange {

struct Prediction {
  grasp::ImageView view;                    // network pixels <-> camera pixels
  grasp::OrangeMaps maps;                   // network outputs (sigmoid on O and Gamma); ORANGE only
  std::vector<cv::Mat> final_quality;       // per bin, network pixels; ORANGE only
  std::optional<grasp::DecodedGrasp> best;  // camera pixels; empty when GG-CNN finds no peak
  std::vector<grasp::DecodedGrasp> per_bin;  // camera pixels, one per bin; ORANGE only
  // Camera pixels: each bin's next peaks after its best (Predictor::keepPeaks); ORANGE only.
  std::vector<grasp::DecodedGrasp> runners_up;
};

// Who runs the forward pass: a chain of oneDNN primitives built once from the weights (the
// default, orange/detail_onednn.h says why it is faster), or libtorch's modules (FP32 only; the
// reference the tests hold the plan against).
enum class Backend { kOneDnn, kTorch };

// The crop (pixels, as prepareDepth's) a model takes of an image through a camera of focal
// length `fx`: card.input_crop, or its metric extent there (metricCrop). Throws orangesim::Error
// for a metric model without fx, naming what to give.
int modelCrop(const ModelCard& card, const cv::Mat& depth, double fx);

class Predictor {
 public:
  // `threads` > 0 sets torch's intra-op threads (process-wide); 0 keeps torch's default.
  explicit Predictor(const Model& model, int threads = 0, Precision precision = Precision::kFloat32,
                     Backend backend = Backend::kOneDnn);
  ~Predictor();

  // `depth` in metres (CV_32F, NaN or 0 where unknown); `crop` as prepareDepth's, -1 for the
  // model's own (modelCrop: what it trained on), which for a metric crop needs the camera's
  // focal length `fx` (pixels). Throws orangesim::Error for a bad image, or a metric model and
  // no fx.
  Prediction predict(const cv::Mat& depth, int crop = -1, double fx = 0) const;

  // ORANGE heads: which grasps each bin offers, in network pixels (grasp::PeakOptions; the
  // default is the paper's one a bin). Throws orangesim::Error for none or a negative distance.
  void keepPeaks(const grasp::PeakOptions& peaks);

 private:
  struct Plan;  // the oneDNN plan (predictor.cc)
  const Model& model_;
  std::shared_ptr<Plan> plan_;
  grasp::PeakOptions peaks_;
};

}  // namespace orangesim::orange
