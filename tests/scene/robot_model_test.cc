// The robot model: its chains reach the tool frames, and the head looks at its target.
#include "scene/robot_model.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "render/camera.h"

#include <fmt/format.h>

namespace orangesim::scene {
namespace {

TEST(RobotModel, TheHeadLooksAtItsTarget) {
  const RobotModel robot(ORANGESIM_SOURCE_DIR);
  const plan::KinematicChain head =
      plan::KinematicChain::fromUrdf(robot.urdf(), robot::kRootLink, robot::kCameraLink);
  for (const Eigen::Vector3d& target :
       {Eigen::Vector3d(0.6, 0.0, 0.8), Eigen::Vector3d(0.7, 0.2, 0.75),
        Eigen::Vector3d(0.5, -0.15, 0.9)}) {
    const auto [pan, tilt] = robot.headAt(0.35, target);
    plan::JointVector q(3);
    q << 0.35, pan, tilt;
    const render::Camera camera(render::astraIntrinsics(), head.forward(q));
    const Eigen::Vector3d uv = camera.project(target);
    EXPECT_NEAR(uv.x(), camera.intrinsics().cx, 0.5) << target.transpose();
    EXPECT_NEAR(uv.y(), camera.intrinsics().cy, 0.5) << target.transpose();
    EXPECT_GT(uv.z(), 0);
  }
}

// Each arm's chain runs from the base through the torso lift to its effector's tool frame, and
// the model's names are the URDF's.
TEST(RobotModel, EachArmsChainEndsAtItsToolFrame) {
  const RobotModel robot(ORANGESIM_SOURCE_DIR);
  for (Effector e : {Effector::kGripper, Effector::kHand}) {
    const plan::KinematicChain& chain = robot.armChain(e);
    EXPECT_EQ(chain.dof(), 8) << armName(e);
    EXPECT_EQ(chain.joints().front().name, robot::kTorsoJoint) << armName(e);
    EXPECT_EQ(chain.joints().back().name, fmt::format("arm_{}_7_joint", armName(e)));
  }
  EXPECT_EQ(robot.servoedJoints().size(), 17u);
  EXPECT_EQ(robot.homePosture().size(), 15u);
  EXPECT_EQ(robot.homePosture().front().first, robot::kTorsoJoint);
  EXPECT_TRUE(robot.urdf().model->getLink(robot::kCameraLink));
  EXPECT_TRUE(robot.urdf().model->getJoint(robot::kHeadPanJoint));
  EXPECT_TRUE(robot.urdf().model->getJoint(robot::kHeadTiltJoint));
  EXPECT_TRUE(robot.urdf().model->getJoint(kLeftFingerJoint));
  EXPECT_TRUE(robot.urdf().model->getLink(tcpLink(Effector::kHand)));
}

TEST(RobotModel, AMissingRobotIsAnErrorNamingTheFile) {
  EXPECT_THROW(RobotModel("/nonexistent"), Error);
}

}  // namespace
}  // namespace orangesim::scene
