// The parallel gripper closes centred and squeezes with its force limit.
#include "sim/gripper_controller.h"

#include <cmath>

#include <gtest/gtest.h>

#include "sim/controller_fixture.h"
#include "sim/joint_controller.h"
#include "sim/world.h"

namespace orangesim::sim {
namespace {

using fixture::post;
using fixture::project;

TEST(ParallelGripper, ClosesCentredAndSqueezesWithItsForceLimit) {
  World world;
  Body& g =
      world.addBody(project("robots/gripper/gripper.urdf"), Pose::Identity(), true, "gripper");
  ParallelGripperController drive(world, g, "gripper_left_finger_joint",
                                  "gripper_right_finger_joint");
  drive.open(0.04);
  world.stepFor(1.5);
  EXPECT_NEAR(drive.fingerPosition(), 0.04, 0.001);
  // A 44 mm block between the pads: the fingers stop at 22 mm each (ROBOT.md's example).
  world.addBody(post("<box size='0.06 0.044 0.04'/>"), poseAt(0.165, 0.0, 0.0), true, "block");
  drive.close();
  world.stepFor(1.5);
  EXPECT_NEAR(drive.fingerPosition(), 0.022, 0.0015);
  EXPECT_LT(drive.asymmetry(), 0.001);
  EXPECT_NEAR(drive.gripForce(), 16.0, 1.0);
  double normal = 0;
  for (const auto& c : world.contacts("block", "gripper")) normal += c.normal_force;
  EXPECT_NEAR(normal, 2 * 16.0, 3.0);  // both pads push with the motor force
}

}  // namespace
}  // namespace orangesim::sim
