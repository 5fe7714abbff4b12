#include "orange/predictor.h"

#include "orange/detail_model.h"
#include "orange/detail_tensors.h"
#include "orange/preprocess.h"

namespace orangesim::orange {

Predictor::Predictor(const Model& model, int threads) : model_(model) {
  if (threads > 0) torch::set_num_threads(threads);
  model_.impl().network->eval();
}

Prediction Predictor::predict(const cv::Mat& depth, int crop) const {
  const ModelCard& card = model_.card();
  const NetworkInput in = prepareDepth(depth, card.input_size, crop);
  Prediction p;
  p.view = in.view;
  internal::HeadOutputs out;
  {
    c10::InferenceMode inference;
    out = model_.impl().network->forward(internal::depthBatch({in.depth}));
  }
  if (card.network.heads == Heads::kOrange) {
    p.maps = internal::orangeMaps(out, 0);
    for (int b = 0; b < p.maps.bins(); ++b)
      p.final_quality.push_back(grasp::finalQuality(p.maps, b));
    const grasp::OrangeDecoding d = grasp::decodeOrange(p.maps, card.width_scale);
    grasp::DecodedGrasp best = d.best;
    best.rect = in.view.toImage(best.rect);
    p.best = best;
    for (grasp::DecodedGrasp g : d.per_bin) {
      g.rect = in.view.toImage(g.rect);
      p.per_bin.push_back(g);
    }
  } else {
    const grasp::GgcnnMaps maps = internal::ggcnnMaps(out, 0);
    grasp::GgcnnDecodeOptions options;
    options.width_scale = card.width_scale;
    std::optional<grasp::DecodedGrasp> g = grasp::decodeGgcnn(maps, options);
    if (g) g->rect = in.view.toImage(g->rect);
    p.best = g;
  }
  return p;
}

}  // namespace orangesim::orange
