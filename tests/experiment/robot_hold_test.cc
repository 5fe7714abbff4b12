#include "experiment/robot_hold.h"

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

// Without friction nothing holds the can up: the judge must see it go.
TEST(RobotHold, FrictionlessCanSlipsOut) {
  RobotHoldScenario s;
  s.object_friction = 0.001;
  const HoldRecord r = runRobotGripperHold(s, kRoot);
  EXPECT_FALSE(r.held);
  EXPECT_EQ(r.reason, "slipped") << r.detail;
}

TEST(RobotHold, GraspOutOfTheTorsosReachIsAnError) {
  RobotHoldScenario s;
  s.grasp_height = 0.5;
  EXPECT_THROW(runRobotGripperHold(s, kRoot), Error);
}

}  // namespace
}  // namespace orangesim::experiment
