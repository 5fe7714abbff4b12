// orange (internal, includes libtorch): the GG-CNN2 and U-Net backbones with ORANGE's or GG-CNN's
// 1x1 heads (ORANGE.md). Only orange/ includes this header: each file that includes torch takes
// half a minute to compile.
#pragma once

#include <torch/torch.h>

#include "orange/network.h"

namespace orangesim::orange::internal {

// The raw head outputs, each [batch, channels, S, S], no activation (sigmoid on graspability and
// orientation is the caller's, as in the loss and at inference). GG-CNN heads have one channel
// each and no graspability or orientation.
struct HeadOutputs {
  torch::Tensor quality, cos, sin, width;
  torch::Tensor graspability, orientation;  // undefined for GG-CNN heads
};

// 1x1 convolutions from the backbone's features to the maps.
struct HeadLayersImpl : torch::nn::Module {
  HeadLayersImpl(int features, const NetworkSpec& spec);
  HeadOutputs forward(const torch::Tensor& features);
  torch::nn::Conv2d quality{nullptr}, cos{nullptr}, sin{nullptr}, width{nullptr},
      graspability{nullptr}, orientation{nullptr};
};
TORCH_MODULE(HeadLayers);

// A network: input [batch, 1, S, S] depth (S divisible by 4 for GG-CNN2, by 16 for the U-Net).
struct NetworkImpl : torch::nn::Module {
  virtual HeadOutputs forward(const torch::Tensor& depth) = 0;
};

std::shared_ptr<NetworkImpl> makeNetwork(const NetworkSpec& spec);

// Trainable parameters (all of them: the count the paper and GG-CNN quote).
std::int64_t parameterCount(torch::nn::Module& module);

}  // namespace orangesim::orange::internal
