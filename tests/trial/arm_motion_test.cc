// An arm's motion executed by the robot's servos: the arm arrives where its trajectory ends, in
// about its duration.
#include "trial/arm_motion.h"

#include <gtest/gtest.h>

#include "plan/cartesian_path.h"
#include "scene/robot_scene.h"
#include "sim/scene.h"

namespace orangesim::trial {
namespace {

TEST(ArmMotion, TheArmArrivesWhereItsTrajectoryEnds) {
  const scene::RobotModel robot(ORANGESIM_SOURCE_DIR);
  const auto world = sim::SceneModel(scene::robotAtTable(robot, 0.72, robot.homePosture())).build();
  sim::Body& body = world->body(scene::robot::kBody);
  const plan::KinematicChain& chain = robot.armChain(scene::Effector::kGripper);
  plan::JointVector home(chain.dof());
  for (int k = 0; k < chain.dof(); ++k)
    home[k] = body.jointPosition(chain.joints()[std::size_t(k)].name);
  plan::JointVector goal = home;
  goal[0] -= 0.05;  // the torso 5 cm down
  goal[4] += 0.2;   // an elbow-ish joint turned
  sim::JointPositionController servos(*world, body, robot.servoedJoints());
  followTrajectory(*world, servos, chain, plan::evenlyTimed({home, goal}, 1.0), 1.0);
  for (int k = 0; k < chain.dof(); ++k)
    EXPECT_NEAR(body.jointPosition(chain.joints()[std::size_t(k)].name), goal[k], 2e-3) << k;
  EXPECT_GE(world->time(), 1.0);
  EXPECT_LT(world->time(), 2.0 + 1e-9);
}

}  // namespace
}  // namespace orangesim::trial
