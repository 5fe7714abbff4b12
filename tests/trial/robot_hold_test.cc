// The whole robot's scripted hold: the gripper on the arm holds the chips can, warm starting
// lets the solver stop early, without friction the can slips, and a grasp out of the torso's
// reach is an error.
#include "trial/robot_hold.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"

namespace orangesim::trial {
namespace {

const std::string kRoot = ORANGESIM_SOURCE_DIR;

const scene::RobotModel& robot() {
  static const scene::RobotModel model(kRoot);
  return model;
}

// The whole robot, every joint servoed, lifts the chips can with its left gripper by the torso
// and holds it for 10 s: friction and the finger motors' force carry the 205 g.
TEST(RobotHold, GripperHoldsTheChipsCanForTenSeconds) {
  const HoldRecord r = runRobotGripperHold(RobotHoldScenario{}, robot(), kRoot);
  EXPECT_TRUE(r.held) << r.reason << ": " << r.detail;
  EXPECT_NEAR(r.held_for, 10.0, 0.01);
  EXPECT_GT(r.lift_height, 0.15);
  EXPECT_GT(r.commanded_force, 5.0);
  EXPECT_LT(r.slip, 0.01);
}

// Warm starting every multibody row (joint rows, contact normals and friction) lets the solver
// stop on its residual: a held can takes well under the 50-iteration cap, where without it
// every step runs all 50.
TEST(RobotHold, WarmStartingLetsTheSolverStopEarly) {
  RobotHoldScenario warm;
  warm.judge.hold_time = 2;
  const HoldRecord w = runRobotGripperHold(warm, robot(), kRoot);
  EXPECT_TRUE(w.held);
  EXPECT_LT(w.solver_iterations, 30);
  RobotHoldScenario cold = warm;
  cold.physics.articulated_warm_start = 0;
  cold.physics.friction_warm_start = 0;
  const HoldRecord c = runRobotGripperHold(cold, robot(), kRoot);
  EXPECT_GT(c.solver_iterations, 45);
}

// Without friction nothing holds the can up: the judge must see it go.
TEST(RobotHold, FrictionlessCanSlipsOut) {
  RobotHoldScenario s;
  s.object_friction = 0.001;
  const HoldRecord r = runRobotGripperHold(s, robot(), kRoot);
  EXPECT_FALSE(r.held);
  EXPECT_EQ(r.reason, "slipped") << r.detail;
}

TEST(RobotHold, GraspOutOfTheTorsosReachIsAnError) {
  RobotHoldScenario s;
  s.grasp_height = 0.5;
  EXPECT_THROW(runRobotGripperHold(s, robot(), kRoot), Error);
}

}  // namespace
}  // namespace orangesim::trial
