// orange (internal, libtorch + oneDNN): a network's forward pass for one image as a chain of
// oneDNN primitives, built once from the network's weights. libtorch 1.13 hands each convolution
// to oneDNN separately: it reorders the input, the weights and the output between its plain
// layout and oneDNN's blocked one on every call, applies ReLU as a separate pass and runs
// transposed convolutions outside oneDNN. Here the activations stay in oneDNN's layout end to
// end, the weights are packed once (batch norm folded in), ReLU is fused into each convolution,
// and the decoders use oneDNN's deconvolution. FP32 or bf16 (bf16 dot products; biases and the
// maps out stay FP32). docs/RESULTS.md has the speed against the compute bound.
#pragma once

#include <memory>

#include "orange/detail_networks.h"

namespace orangesim::orange::internal {

class OneDnnPlan {
 public:
  // The network in eval mode (batch norm uses its running statistics) for size x size inputs.
  // Later changes to the network's weights are not seen: build a new plan.
  OneDnnPlan(NetworkImpl& network, const NetworkSpec& spec, int size, bool bf16);
  ~OneDnnPlan();

  // `depth`: [1, 1, size, size] float. The head outputs as the network's forward gives them.
  HeadOutputs forward(const torch::Tensor& depth);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace orangesim::orange::internal
