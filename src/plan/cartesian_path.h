// plan: straight lines of the tool in Cartesian space turned into joint paths (IK step by step,
// seeded with the last solution), and a path timed at a constant speed: the approach to a grasp
// and the lift after it, which must be straight, not merely collision-free.
#pragma once

#include <optional>
#include <vector>

#include "core/pose.h"
#include "plan/kinematics.h"
#include "plan/planner.h"

namespace orangesim::plan {

// Joint positions along a straight TCP line from `from` to `to` (the chain at `start` is at
// `from`), one IK solution per `step` metres seeded with the previous; none when a step has no
// solution or a joint jumps by more than `max_jump` rad (a flip of the arm, not a straight line).
std::optional<std::vector<JointVector>> straightPath(const KinematicChain& chain,
                                                     const JointVector& start, const Pose& from,
                                                     const Pose& to, double step = 0.01,
                                                     double max_jump = 0.3);

// `path` timed at a constant pace: waypoints evenly spaced over `duration` seconds.
Trajectory evenlyTimed(const std::vector<JointVector>& path, double duration);

}  // namespace orangesim::plan
