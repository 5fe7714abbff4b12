// The robot's home posture at its table: collision-free with the planner's margin, touching
// itself nowhere it does not already touch at the zero posture, and inside the joint limits.
// The floor catches what falls off the table.
#include "scene/robot_scene.h"

#include <set>

#include <gtest/gtest.h>

#include "plan/collision.h"
#include "sim/body.h"
#include "sim/joint_controller.h"
#include "sim/scene.h"

namespace orangesim::scene {
namespace {

const RobotModel& robot() {
  static const RobotModel model(ORANGESIM_SOURCE_DIR);
  return model;
}

std::set<std::pair<std::string, std::string>> selfContacts(const plan::CollisionChecker& c) {
  std::set<std::pair<std::string, std::string>> pairs;
  for (const plan::Collision& x : c.snapshotContacts()) pairs.insert({x.a, x.b});
  return pairs;
}

TEST(RobotScene, TheHomePostureIsClearOfTheTableAndOfItself) {
  const auto zero_world = sim::SceneModel(robotAtTable(robot(), 0.72, {})).build();
  const auto at_zero = selfContacts(plan::CollisionChecker(*zero_world, "robot"));

  const auto world = sim::SceneModel(robotAtTable(robot(), 0.72, robot().homePosture())).build();
  const sim::Body& body = world->body(robot::kBody);
  const plan::CollisionChecker checker(*world, "robot");
  plan::Collision why;
  EXPECT_TRUE(checker.isFree(&why)) << why.a << " / " << why.b << " at " << why.distance << " m";
  for (const auto& pair : selfContacts(checker))
    EXPECT_TRUE(at_zero.count(pair)) << pair.first << " touches " << pair.second << " at home";
  // Either arm's plan may lower the torso: the arms stay clear of the table all the way down.
  const plan::KinematicChain& chain = robot().armChain(Effector::kGripper);
  plan::JointVector q(chain.dof());
  for (int k = 0; k < chain.dof(); ++k)
    q[k] = body.jointPosition(chain.joints()[std::size_t(k)].name);
  for (double torso = 0.35; torso > -1e-9; torso -= 0.01) {
    q[0] = torso;
    EXPECT_TRUE(checker.isFree(chain, q, &why))
        << "torso at " << torso << " m: " << why.a << " / " << why.b << " at " << why.distance;
  }
  for (const auto& [joint, position] : robot().homePosture()) {
    const sim::Joint& j = body.joint(joint);
    EXPECT_GE(position, j.lower) << joint;
    EXPECT_LE(position, j.upper) << joint;
    EXPECT_NEAR(body.jointPosition(joint), position, 1e-6) << joint;
  }
}

// An object pushed off the table lands on the floor (top at z = 0) and stays there, where the
// trial can see it and call it knocked off, instead of falling without end.
TEST(RobotScene, TheFloorCatchesWhatFallsOffTheTable) {
  // Beside the table (its edge at y = 0.4 m), above the table's height.
  sim::SceneDescription d = robotAtTable(robot(), 0.72, robot().homePosture());
  d.bodies.push_back(
      objectOnTable(objectUrdfPath(ORANGESIM_SOURCE_DIR, "001_chips_can"), 0.8, 0.6, 0, 0.749));
  const auto world = sim::SceneModel(d).build();
  sim::JointPositionController servos(*world, world->body(robot::kBody),
                                      robot().servoedJoints());  // as in a trial
  const sim::Body& can = world->body(kObjectBody);
  world->stepFor(2.0);
  EXPECT_NEAR(can.worldBounds().min().z(), 0.0, 0.01);
  EXPECT_LT(can.baseLinearVelocity().norm(), 0.05);
}

}  // namespace
}  // namespace orangesim::scene
