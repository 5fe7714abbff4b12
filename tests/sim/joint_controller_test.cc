// The joint position controller reaches its targets within the joints' velocity limits.
#include "sim/joint_controller.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/units.h"
#include "sim/controller_fixture.h"
#include "sim/world.h"

namespace orangesim::sim {
namespace {

using fixture::project;

TEST(JointPositionController, ReachesTargetsWithinVelocityLimits) {
  WorldSettings s;
  s.gravity.setZero();
  World world(s);
  Body& robot =
      world.addBody(project("robots/tiago_dual/tiago_dual.urdf"), Pose::Identity(), true, "tiago");
  JointPositionController arm(world, robot,
                              {"arm_left_1_joint", "arm_left_4_joint", "torso_lift_joint"});
  arm.setTarget("arm_left_1_joint", 0.5);
  arm.setTarget("arm_left_4_joint", 1.0);
  arm.setTarget("torso_lift_joint", 0.2);
  double fastest = 0;
  for (int i = 0; i < 240 * 4; ++i) {
    world.step();
    fastest = std::max(fastest, std::abs(robot.jointVelocity("torso_lift_joint")));
  }
  EXPECT_LT(arm.maxError(), 0.01);
  EXPECT_LE(fastest, 0.07 * 1.05);          // the torso's 0.07 m/s limit
  arm.setTarget("arm_left_4_joint", 10.0);  // clamped to the 135-degree limit
  EXPECT_NEAR(arm.target("arm_left_4_joint"), 135 * kPi / 180, 1e-9);
}

}  // namespace
}  // namespace orangesim::sim
