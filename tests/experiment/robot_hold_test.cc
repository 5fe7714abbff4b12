#include "experiment/robot_hold.h"

#include "experiment/scenario_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"

namespace orangesim::experiment {
namespace {

const std::string kRoot = ORANGESIM_SOURCE_DIR;

// The whole robot, every joint servoed, lifts the chips can with its left gripper by the torso
// and holds it for 10 s: friction and the finger motors' force carry the 205 g.
TEST(RobotHold, GripperHoldsTheChipsCanForTenSeconds) {
  const HoldRecord r = runRobotGripperHold(RobotHoldScenario{}, kRoot);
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
  const HoldRecord w = runRobotGripperHold(warm, kRoot);
  EXPECT_TRUE(w.held);
  EXPECT_LT(w.solver_iterations, 30);
  RobotHoldScenario cold = warm;
  cold.physics.articulated_warm_start = 0;
  cold.physics.friction_warm_start = 0;
  const HoldRecord c = runRobotGripperHold(cold, kRoot);
  EXPECT_GT(c.solver_iterations, 45);
}

// Without friction nothing holds the can up: the judge must see it go.
TEST(RobotHold, FrictionlessCanSlipsOut) {
  RobotHoldScenario s;
  s.object_friction = 0.001;
  const HoldRecord r = runRobotGripperHold(s, kRoot);
  EXPECT_FALSE(r.held);
  EXPECT_EQ(r.reason, "slipped") << r.detail;
}

TEST(RobotHoldScenarioFile, ParsesTheShippedScenarioAndNamesBadKeys) {
  const Config shipped = Config::load(kRoot + "/experiments/hold/chips_can_robot.yaml");
  ASSERT_TRUE(isRobotHoldScenario(shipped));
  const RobotHoldScenario s = parseRobotHoldScenario(shipped, kRoot);
  EXPECT_EQ(s.name, "chips_can_robot");
  EXPECT_EQ(s.object_id, "001_chips_can");
  EXPECT_DOUBLE_EQ(s.grasp_height, 0.12);
  EXPECT_DOUBLE_EQ(s.lift, 0.2);
  try {
    parseRobotHoldScenario(
        Config::parse("object: 001_chips_can\neffector: robot_gripper\ngrasp: {}\n", "bad.yaml"),
        kRoot);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("grasp"));
  }
  EXPECT_THROW(
      parseRobotHoldScenario(
          Config::parse("object: 999_nothing\neffector: robot_gripper\n", "bad.yaml"), kRoot),
      Error);
}

TEST(RobotHold, GraspOutOfTheTorsosReachIsAnError) {
  RobotHoldScenario s;
  s.grasp_height = 0.5;
  EXPECT_THROW(runRobotGripperHold(s, kRoot), Error);
}

}  // namespace
}  // namespace orangesim::experiment
