// orange (internal, includes libtorch): the GG-CNN2 and U-Net backbones with ORANGE's or GG-CNN's
// 1x1 heads (ORANGE.md). Only orange/ includes this header: each file that includes torch takes
// half a minute to compile.
#pragma once

#include <torch/torch.h>

#include "orange/network.h"
#include "orange/precision.h"

namespace orangesim::orange::internal {

// The raw head outputs, each [batch, channels, S, S], no activation (sigmoid on graspability and
// orientation is the caller's, as in the loss and at inference). GG-CNN heads have one channel
// each and no graspability or orientation.
struct HeadOutputs {
  torch::Tensor quality, cos, sin, width;
  torch::Tensor graspability, orientation;  // undefined for GG-CNN heads
};

// The 1x1 heads from the backbone's features to the maps, as one convolution whose output channels
// are split into the maps (NetworkSpec::outputChannels: Q, cos, sin, W per bin, then Γ and O for
// ORANGE). The same weights as one 1x1 convolution per map, in one pass over the features. The
// maps come out float and NCHW whatever the backbone ran in.
struct HeadLayersImpl : torch::nn::Module {
  HeadLayersImpl(int features, const NetworkSpec& spec);
  HeadOutputs forward(const torch::Tensor& features);
  torch::nn::Conv2d maps{nullptr};
  int bins = 1;
  bool orange = false;
};
TORCH_MODULE(HeadLayers);

// The heads' output channels ([batch, spec.outputChannels(), S, S]) split into the maps.
HeadOutputs splitHeads(const torch::Tensor& all, const NetworkSpec& spec);

// A transposed convolution of stride 2 — 3x3 with padding 1 and output padding 1 (GG-CNN2's
// decoder) or 2x2 (the U-Net's) — computed as the equivalent ordinary convolution to 4x the
// channels (one set per output pixel phase; 2x2 and 1x1 kernels) and a pixel shuffle. The
// parameters are the transposed convolution's own ([in, out, k, k] and [out]). libtorch 1.13 runs
// transposed convolutions several times slower than oneDNN's ordinary ones, and its bf16 path for
// them computes the wrong shape (docs/RESULTS.md); the rearrangement is differentiable, so
// training uses it too.
struct SubpixelTransposedConvImpl : torch::nn::Module {
  SubpixelTransposedConvImpl(int in, int out, int kernel);
  torch::Tensor forward(const torch::Tensor& x);
  // The ordinary convolution's kernel, [4 * out, in, 2, 2] (from 3x3) or [4 * out, in, 1, 1]
  // (from 2x2), output channel o * 4 + 2 * py + px for output pixel phase (py, px). A 3x3 one reads
  // the input padded by one pixel on the bottom and right.
  torch::Tensor kernel() const;
  torch::Tensor weight, bias;
};
TORCH_MODULE(SubpixelTransposedConv);

// 2x2 max pooling of stride 2. Without gradients it is the maximum of four strided views, which
// libtorch 1.13 runs about 10x faster than max_pool2d on one image; with them, max_pool2d.
torch::Tensor maxPool2(const torch::Tensor& x);

// A network: input [batch, 1, S, S] depth (S divisible by 4 for GG-CNN2, by 16 for the U-Net).
struct NetworkImpl : torch::nn::Module {
  virtual HeadOutputs forward(const torch::Tensor& depth) = 0;
  // Channels-last (NHWC) weights and activations, the layout oneDNN's training kernels run
  // fastest in: converts the 4-D parameters, and forward() its input. Mixing layouts costs more
  // than either (a mixed-layout ReLU or batch-norm backward is 5-10x slower), so every
  // activation, and every gradient, stays in this one.
  void useChannelsLast();
  bool channelsLast() const { return channels_last_; }

 protected:
  // The input in the network's layout.
  torch::Tensor inLayout(const torch::Tensor& x) const;
  bool channels_last_ = false;
};

std::shared_ptr<NetworkImpl> makeNetwork(const NetworkSpec& spec);

// The forward pass in `precision`: bf16 under libtorch's CPU autocast (convolutions on bf16
// copies of the float weights, so gradients and Adam stay float). The outputs are float either way.
HeadOutputs forwardIn(NetworkImpl& network, const torch::Tensor& depth, Precision precision);

// Trainable parameters (all of them: the count the paper and GG-CNN quote).
std::int64_t parameterCount(torch::nn::Module& module);

}  // namespace orangesim::orange::internal
