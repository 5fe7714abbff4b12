// tests (plan): the robot's URDF, read once, its left-arm chain, and random joint values within
// limits, shared by the planning tests.
#pragma once

#include <string>

#include "core/rng.h"
#include "plan/kinematics.h"
#include "sim/urdf_loader.h"

namespace orangesim::plan::fixture {

inline const sim::UrdfFile& robotUrdf() {
  static const sim::UrdfFile urdf =
      sim::loadUrdf(std::string(ORANGESIM_SOURCE_DIR) + "/robots/tiago_dual/tiago_dual.urdf");
  return urdf;
}

// The torso lift and the left arm, base to the gripper's grasping frame.
inline KinematicChain leftArm() {
  return KinematicChain::fromUrdf(robotUrdf(), "base_footprint", "gripper_grasping_frame");
}

inline JointVector randomWithinLimits(const KinematicChain& chain, Rng& rng) {
  JointVector q(chain.dof());
  for (int i = 0; i < chain.dof(); ++i)
    q[i] = uniform(rng, chain.joints()[std::size_t(i)].lower, chain.joints()[std::size_t(i)].upper);
  return q;
}

}  // namespace orangesim::plan::fixture
