// trial: an arm's motion for one grasp (the planned path to the pre-grasp, the straight approach
// and the straight lift, as joint waypoints of its chain) and its execution by the robot's joint
// servos, step by step in the World.
#pragma once

#include <vector>

#include "plan/kinematics.h"
#include "plan/planner.h"
#include "sim/joint_controller.h"
#include "sim/world.h"

namespace orangesim::trial {

// What the arm does to execute a grasp, found while judging its feasibility.
struct ArmMotion {
  std::vector<plan::JointVector> to_pregrasp;  // planned, home ... pre-grasp
  std::vector<plan::JointVector> approach;     // pre-grasp ... grasp, 1 cm steps
  std::vector<plan::JointVector> lift;         // grasp ... lifted
  double approach_length = 0;                  // m from the pre-grasp to the grasp
};

// Follows trajectory `t` of `chain`'s joints with the servos, a target per world step, then
// waits up to `settle` s for them to arrive (within 1 mrad or mm).
void followTrajectory(sim::World& world, sim::JointPositionController& servos,
                      const plan::KinematicChain& chain, const plan::Trajectory& t, double settle);

}  // namespace orangesim::trial
