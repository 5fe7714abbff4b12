// orange (internal, libtorch): one item of a batch of head outputs decoded into grasps in the
// network's pixels, as the model's card says (ORANGE's per-bin final quality, leaving out heads
// that no loss term trained; or the GG-CNN baseline's filtered peak). The predictor and the
// trainer's validation share it.
#pragma once

#include <optional>
#include <vector>

#include "grasp/decode.h"
#include "grasp/maps.h"
#include "orange/detail_networks.h"
#include "orange/model.h"

namespace orangesim::orange::internal {

struct DecodedOutputs {
  grasp::OrangeMaps maps;                       // ORANGE only
  std::vector<cv::Mat> final_quality;           // ORANGE only, per bin
  std::optional<grasp::DecodedGrasp> best;      // empty when GG-CNN finds no peak
  std::vector<grasp::DecodedGrasp> per_bin;     // ORANGE only
  std::vector<grasp::DecodedGrasp> runners_up;  // ORANGE only, with peaks.per_bin > 1
};

// `peaks`: which grasps each ORANGE bin offers (the default: the paper's one).
DecodedOutputs decodeOutputs(const ModelCard& card, const HeadOutputs& out, int index,
                             const grasp::PeakOptions& peaks = {});

}  // namespace orangesim::orange::internal
