// orange (internal, libtorch): ORANGE's loss and the GG-CNN loss (ORANGE.md "Loss"). Every ORANGE
// term can be switched off, so that the paper's ablation rows can be rerun:
//   L = BCE(O) + BCE(Gamma) + N * [MSE(Q) + MSE(cos) + MSE(sin) + MSE(W) + MSE(Q * sigma(O), Q_gt)]
// with all terms means over their maps and the BCEs on logits. With `masked_geometry` the cos, sin
// and W means run over the grasp pixels only (Q_gt > 0; each bin its own).
#pragma once

#include <torch/torch.h>

#include "orange/detail_networks.h"
#include "orange/loss_switches.h"

namespace orangesim::orange::internal {

// Ground-truth maps in the heads' layout ([batch, N, S, S]; graspability [batch, 1, S, S]).
struct Targets {
  torch::Tensor quality, cos, sin, width, occupancy, graspability;
};

struct LossTerms {
  torch::Tensor total;  // scalar, differentiable
  // The terms as they enter the total (already times N where ORANGE.md has it); 0 when off.
  double regression = 0, orientation = 0, graspability = 0, attention = 0;
};

LossTerms orangeLoss(const HeadOutputs& out, const Targets& t, const LossSwitches& on);
// GG-CNN: MSE of Q, cos, sin and W (one channel each); of the switches only `masked_geometry`
// applies.
LossTerms ggcnnLoss(const HeadOutputs& out, const Targets& t, const LossSwitches& on);

}  // namespace orangesim::orange::internal
