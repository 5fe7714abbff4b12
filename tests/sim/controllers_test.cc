#include <cmath>

#include <gtest/gtest.h>

#include "sim/gripper_controller.h"
#include "sim/hand_controller.h"
#include "sim/joint_controller.h"
#include "sim/world.h"

namespace orangesim::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

UrdfFile project(const std::string& path) {
  return loadUrdf(std::string(ORANGESIM_SOURCE_DIR) + "/" + path);
}

// A fixed post to close on: a box or a z-axis cylinder.
UrdfFile post(const std::string& geometry) {
  return parseUrdf(
      "<robot name='post'><link name='post'><inertial><mass value='1'/><inertia ixx='1' ixy='0' "
      "ixz='0' "
      "iyy='1' iyz='0' izz='1'/></inertial><collision><geometry>" +
          geometry + "</geometry></collision></link></robot>",
      "post.urdf");
}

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

TEST(UnderactuatedHand, ClosingOnNothingCurlsEveryJointToItsLimit) {
  WorldSettings s;
  s.time_step = 1.0 / 1000;
  World world(s);
  Body& hand = world.addBody(project("robots/hand/hand.urdf"), Pose::Identity(), true, "hand");
  UnderactuatedHandController drive(world, hand, UnderactuatedHandController::hey5Actuators());
  drive.close();
  world.stepFor(2.0);
  for (const Joint& j : hand.joints()) {
    if (!j.moves()) continue;
    EXPECT_NEAR(hand.jointPosition(j.name), 45 * kPi / 180, 0.03) << j.name;
  }
  drive.open();
  world.stepFor(2.0);
  EXPECT_LT(hand.jointPosition("hand_index_1_joint"), 0.1);
}

TEST(UnderactuatedHand, DistalPhalangesWrapAfterTheProximalOneStops) {
  WorldSettings s;
  s.time_step = 1.0 / 1000;
  World world(s);
  Body& hand = world.addBody(project("robots/hand/hand.urdf"), Pose::Identity(), true, "hand");
  // A vertical bar across all fingers, just above the proximal phalanges.
  world.addBody(post("<cylinder radius='0.012' length='0.2'/>"), poseAt(0.145, 0.024, 0.0), true,
                "bar");
  UnderactuatedHandController drive(world, hand, UnderactuatedHandController::hey5Actuators());
  drive.close();
  double proximal_stop = -1, distal_at_stop = 0;
  while (world.time() < 2.0) {
    world.step();
    const double v = hand.jointVelocity("hand_index_1_joint");
    if (proximal_stop < 0 && world.time() > 0.05 &&
        hand.jointPosition("hand_index_1_joint") > 0.05 && std::abs(v) < 0.01) {
      proximal_stop = world.time();
      distal_at_stop = hand.jointPosition("hand_index_3_joint");
    }
  }
  ASSERT_GT(proximal_stop, 0) << "the proximal phalanx never stopped";
  const double proximal = hand.jointPosition("hand_index_1_joint");
  EXPECT_LT(proximal, 40 * kPi / 180);  // held back by the bar, not at its limit
  EXPECT_GT(hand.jointPosition("hand_index_3_joint") - distal_at_stop,
            5 * kPi / 180);  // kept flexing
  EXPECT_FALSE(world.contacts("hand", "bar").empty());
}

}  // namespace
}  // namespace orangesim::sim
