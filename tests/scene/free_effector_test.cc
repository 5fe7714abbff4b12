// The free end effectors on their mounts: the models' files and frames, mount joints that put the
// tool frame where it is asked, and a straight line the mount follows to its end.
#include "scene/free_effector.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "sim/scene.h"
#include "testutil/error_of.h"

namespace orangesim::scene {
namespace {

const std::string kRoot = ORANGESIM_SOURCE_DIR;

TEST(FreeEffector, ModelsNameTheirFilesAndFrames) {
  const EffectorModel g = effectorModel(Effector::kGripper, kRoot, 2);
  EXPECT_THAT(g.urdf, ::testing::EndsWith("robots/gripper/gripper_free_jaw_2cm.urdf"));
  EXPECT_EQ(g.tcp_link, "gripper_grasping_frame");
  EXPECT_EQ(effectorModel(Effector::kHand, kRoot).mount_link, "hand_link");
  EXPECT_THAT(testing::errorOf([&] { effectorModel(Effector::kGripper, kRoot, 5); }),
              ::testing::HasSubstr("5 cm"));
  EXPECT_EQ(mountJointNames().size(), 6u);
}

// The mount's joints put the tool frame at the target; a straight line ends there.
TEST(FreeEffector, TheMountPutsTheToolFrameWhereAsked) {
  const EffectorModel em = effectorModel(Effector::kGripper, kRoot);
  sim::SceneDescription d;
  d.physics.gravity.setZero();
  d.bodies.push_back(sim::sceneBody("effector", em.urdf, Pose::Identity(), true));
  const sim::SceneModel model(d);
  const auto world = model.build();
  sim::Body& body = world->body("effector");
  const Pose mount_to_tcp = sim::fixedTransform(model.urdf("effector"), em.mount_link, em.tcp_link);
  Pose target = poseAt(0.3, -0.1, 0.5);
  target.rotate(Eigen::AngleAxisd(2.0, Eigen::Vector3d(0, 1, 1).normalized()));
  const auto q = mountJoints(target, mount_to_tcp);
  for (std::size_t i = 0; i < 6; ++i) body.resetJoint(mountJointNames()[i], q[i]);
  EXPECT_TRUE(body.linkPose(em.tcp_link).isApprox(target, 1e-6));

  Mount mount(*world, body, mount_to_tcp);
  const Pose end = shifted(target, Eigen::Vector3d(0, 0, 0.05));
  straightLine(*world, mount, target, end, 0.1);
  EXPECT_LT((body.linkPose(em.tcp_link).translation() - end.translation()).norm(), 0.005);
}

}  // namespace
}  // namespace orangesim::scene
