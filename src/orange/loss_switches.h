// orange: which terms of ORANGE's loss a model trains with (ORANGE.md "Loss"), so that the
// paper's ablation rows can be rerun. Plain C++: a model card records them.
#pragma once

namespace orangesim::orange {

struct LossSwitches {
  bool regression = true;    // MSE of Q, cos, sin and W
  bool orientation = true;   // BCE of the bin occupancy O ("bin classification")
  bool graspability = true;  // BCE of Gamma
  bool attention = true;     // MSE of Q * sigma(O) against Q_gt
  // Not in the paper: cos, sin and W are scored only on grasp pixels (Q_gt > 0), Q everywhere.
  // With sparse annotations (a simulated set has about 9 grasps an image, Jacquard hundreds) the
  // paper's all-pixel mean pulls the angle to the background's 0 and the opening to 0, so the
  // decoded grasp at the best Q has no width; scored on grasps, W learns the opening given a grasp.
  bool masked_geometry = false;
};

}  // namespace orangesim::orange
