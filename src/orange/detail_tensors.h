// orange (internal, libtorch): grasp/'s maps and depth images as tensors and back, in the heads'
// layout ([batch, channels, S, S], float32).
#pragma once

#include <vector>

#include <torch/torch.h>
#include <opencv2/core.hpp>

#include "grasp/maps.h"
#include "orange/detail_loss.h"
#include "orange/detail_networks.h"

namespace orangesim::orange::internal {

// Prepared depth images (S x S CV_32F each) as a [batch, 1, S, S] tensor.
torch::Tensor depthBatch(const std::vector<cv::Mat>& depths);

// Ground-truth ORANGE maps of a batch as loss targets.
Targets orangeTargets(const std::vector<grasp::OrangeMaps>& maps);
// Ground-truth GG-CNN maps of a batch (one channel each; no occupancy or graspability).
Targets ggcnnTargets(const std::vector<grasp::GgcnnMaps>& maps);

// Item `index` of a batch of ORANGE head outputs as maps for grasp/'s decoder, with the sigmoid
// applied to the occupancy and graspability logits.
grasp::OrangeMaps orangeMaps(const HeadOutputs& out, int index);
// The same for GG-CNN heads (no activation: the baseline regresses Q directly).
grasp::GgcnnMaps ggcnnMaps(const HeadOutputs& out, int index);

}  // namespace orangesim::orange::internal
