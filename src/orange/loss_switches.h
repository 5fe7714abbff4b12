// orange: which terms of ORANGE's loss a model trains with (ORANGE.md "Loss"), so that the
// paper's ablation rows can be rerun. Plain C++: a model card records them.
#pragma once

namespace orangesim::orange {

struct LossSwitches {
  bool regression = true;    // MSE of Q, cos, sin and W
  bool orientation = true;   // BCE of the bin occupancy O ("bin classification")
  bool graspability = true;  // BCE of Gamma
  bool attention = true;     // MSE of Q * sigma(O) against Q_gt
};

}  // namespace orangesim::orange
