#include "orange/predictor.h"

#include <fmt/format.h>

#include "core/error.h"
#include "orange/detail_decode.h"
#include "orange/detail_model.h"
#include "orange/detail_onednn.h"
#include "orange/detail_tensors.h"
#include "orange/preprocess.h"

namespace orangesim::orange {

namespace internal {

DecodedOutputs decodeOutputs(const ModelCard& card, const HeadOutputs& out, int index,
                             const grasp::PeakOptions& peaks) {
  DecodedOutputs d;
  if (card.network.heads == Heads::kOrange) {
    d.maps = orangeMaps(out, index);
    // A head trained by no loss term gives noise; the final quality leaves it out (factor 1).
    if (!card.loss.graspability) d.maps.graspability.setTo(1.0);
    if (!card.loss.orientation && !card.loss.attention)
      for (cv::Mat& o : d.maps.occupancy) o.setTo(1.0);
    for (int b = 0; b < d.maps.bins(); ++b)
      d.final_quality.push_back(grasp::finalQuality(d.maps, b));
    grasp::OrangeDecodeOptions options;
    options.width_scale = card.width_scale;
    options.sigma = card.decode_sigma;
    options.peaks = peaks;
    grasp::OrangeDecoding decoded = grasp::decodeOrange(d.maps, options);
    d.best = decoded.best;
    d.per_bin = std::move(decoded.per_bin);
    d.runners_up = std::move(decoded.runners_up);
  } else {
    grasp::GgcnnDecodeOptions options;
    options.width_scale = card.width_scale;
    d.best = grasp::decodeGgcnn(ggcnnMaps(out, index), options);
  }
  return d;
}

}  // namespace internal

struct Predictor::Plan {
  std::unique_ptr<internal::OneDnnPlan> onednn;
};

Predictor::Predictor(const Model& model, int threads, Precision precision, Backend backend)
    : model_(model) {
  if (threads > 0) torch::set_num_threads(threads);
  model_.impl().network->eval();
  if (backend == Backend::kOneDnn) {
    plan_ = std::make_shared<Plan>();
    plan_->onednn = std::make_unique<internal::OneDnnPlan>(
        *model_.impl().network, model.card().network, model.card().input_size,
        precision == Precision::kBFloat16);
  } else if (precision != Precision::kFloat32) {
    throw Error("predictor: libtorch's forward pass runs in FP32 only (bf16 runs on oneDNN)");
  }
}

Predictor::~Predictor() = default;

void Predictor::keepPeaks(const grasp::PeakOptions& peaks) {
  if (peaks.per_bin < 1 || peaks.distance < 0 || peaks.border < 0)
    throw Error(
        fmt::format("predictor: {} grasps a bin, {} px apart, {} px from the edge: give at "
                    "least one, and no negative distances",
                    peaks.per_bin, peaks.distance, peaks.border));
  peaks_ = peaks;
}

int modelCrop(const ModelCard& card, const cv::Mat& depth, double fx) {
  if (card.input_extent <= 0) return card.input_crop;
  if (!(fx > 0))
    throw Error(fmt::format(
        "this model sees {:.3f} m squares (input_extent_m in its card): it needs the camera's "
        "focal length (a scene file's intrinsics, camera.json, or --fx)",
        card.input_extent));
  return metricCrop(depth, card.input_extent, fx);
}

Prediction Predictor::predict(const cv::Mat& depth, int crop, double fx) const {
  const ModelCard& card = model_.card();
  const NetworkInput in =
      prepareDepth(depth, card.input_size, crop < 0 ? modelCrop(card, depth, fx) : crop);
  internal::HeadOutputs out;
  {
    c10::InferenceMode inference;
    const torch::Tensor x = internal::depthBatch({in.depth});
    out = plan_ ? plan_->onednn->forward(x) : model_.impl().network->forward(x);
  }
  internal::DecodedOutputs d = internal::decodeOutputs(card, out, 0, peaks_);
  Prediction p;
  p.view = in.view;
  p.maps = std::move(d.maps);
  p.final_quality = std::move(d.final_quality);
  if (d.best) {
    d.best->rect = in.view.toImage(d.best->rect);
    p.best = d.best;
  }
  // Network pixels to camera pixels, in place.
  for (auto* grasps : {&d.per_bin, &d.runners_up})
    for (grasp::DecodedGrasp& g : *grasps) g.rect = in.view.toImage(g.rect);
  p.per_bin = std::move(d.per_bin);
  p.runners_up = std::move(d.runners_up);
  return p;
}

}  // namespace orangesim::orange
