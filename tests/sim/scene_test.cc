// A scene description built into worlds: every world of one model is the same, the overrides
// (joints, friction, per-link contacts, box colours) reach it, a parsed URDF is shared rather than
// read again, and a body added after the build gets the same treatment.
#include "sim/scene.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include "core/error.h"
#include "testutil/error_of.h"

namespace orangesim::sim {
namespace {

const std::string kRoot = ORANGESIM_SOURCE_DIR;

SceneDescription canOnATable() {
  SceneDescription d;
  d.boxes.push_back(sceneBox("table", {1, 1, 0.1}, poseAt(0, 0, -0.05), 0.8));
  d.boxes.back().rgba = Eigen::Vector4f(1, 0, 0, 1);
  d.bodies.push_back(sceneBody("can", kRoot + "/objects/001_chips_can/001_chips_can.urdf",
                               poseAt(0, 0, 0.001), false, 0.3));
  return d;
}

TEST(SceneModel, EveryWorldOfOneModelIsTheSame) {
  const SceneModel model(canOnATable());
  const auto a = model.build(), b = model.build();
  a->stepFor(0.5);
  b->stepFor(0.5);
  EXPECT_EQ(a->body("can").linkPose(-1).matrix(), b->body("can").linkPose(-1).matrix());
  EXPECT_EQ(a->staticBoxes().front().rgba, Eigen::Vector4f(1, 0, 0, 1));
  EXPECT_FLOAT_EQ(a->body("can").collider(-1)->getFriction(), 0.3f);
}

TEST(SceneModel, JointsAndPerLinkContactsReachTheWorld) {
  SceneDescription d;
  SceneBody gripper =
      sceneBody("gripper", kRoot + "/robots/gripper/gripper.urdf", Pose::Identity(), true);
  gripper.joints["gripper_left_finger_joint"] = 0.03;
  gripper.contacts["gripper_left_finger_link"] = LinkContact{0.2, -1, 0.05};
  d.bodies.push_back(gripper);
  const auto world = SceneModel(d).build();
  const Body& g = world->body("gripper");
  EXPECT_NEAR(g.jointPosition("gripper_left_finger_joint"), 0.03, 1e-9);
  const int link = g.linkIndex("gripper_left_finger_link");
  EXPECT_FLOAT_EQ(g.collider(link)->getFriction(), 0.2f);
  EXPECT_FLOAT_EQ(g.collider(link)->getSpinningFriction(), 0.05f);
}

TEST(SceneModel, AParsedUrdfIsUsedAsItIs) {
  SceneDescription d = canOnATable();
  // A path that does not exist: the parsed file is what counts.
  d.bodies.front().parsed =
      std::make_shared<const UrdfFile>(loadUrdf(kRoot + "/objects/016_pear/016_pear.urdf"));
  d.bodies.front().urdf = "/nonexistent.urdf";
  const SceneModel model(d);
  EXPECT_EQ(model.urdf("can").path, kRoot + "/objects/016_pear/016_pear.urdf");
  EXPECT_THAT(testing::errorOf([&] { model.urdf("mug"); }), ::testing::HasSubstr("mug"));
}

TEST(SceneModel, ABodyAddedLaterGetsItsOverrides) {
  const auto world = SceneModel(canOnATable()).build();
  const SceneBody pear = sceneBody("pear", kRoot + "/objects/016_pear/016_pear.urdf",
                                   poseAt(0.3, 0, 0.01), false, 0.9);
  Body& b = addSceneBody(*world, pear, loadUrdf(pear.urdf));
  EXPECT_FLOAT_EQ(b.collider(-1)->getFriction(), 0.9f);
  EXPECT_NEAR(b.linkPose(-1).translation().x(), 0.3, 1e-6);
  EXPECT_EQ(&world->body("pear"), &b);
}

TEST(SceneModel, ABadUrdfIsAnErrorNamingIt) {
  SceneDescription d;
  d.bodies.push_back(sceneBody("ghost", "/nonexistent/ghost.urdf", Pose::Identity()));
  EXPECT_THAT(testing::errorOf([&] { SceneModel m(d); }), ::testing::HasSubstr("ghost.urdf"));
}

// A locked joint is built rigid where it was set: its links lie where the moving joint at that
// position puts them and stay there under gravity, it reads its position, and it cannot be moved
// or servoed; the multibody has that many degrees of freedom fewer.
TEST(SceneModel, ALockedJointIsRigidWhereItWasSet) {
  const std::string hand = kRoot + "/robots/hand/hand.urdf";
  SceneDescription moving;
  Pose base = poseAt(0, 0, 0.5);
  base.rotate(Eigen::AngleAxisd(1.5, Eigen::Vector3d::UnitX()));  // the joints' axes near level
  moving.bodies.push_back(sceneBody("hand", hand, base, true));
  moving.bodies.back().joints = {{"hand_index_1_joint", 0.6}, {"hand_index_2_joint", -0.3}};
  SceneDescription locked = moving;
  locked.bodies.back().locked_joints = {"hand_index_1_joint", "hand_index_2_joint",
                                        "hand_index_3_joint"};
  const auto a = SceneModel(moving).build(), b = SceneModel(locked).build();
  Body &free = a->body("hand"), &rigid = b->body("hand");
  EXPECT_EQ(rigid.multibody()->getNumDofs(), free.multibody()->getNumDofs() - 3);
  for (const char* link : {"hand_index_1_link", "hand_index_2_link", "hand_index_3_link"})
    EXPECT_TRUE(rigid.linkPose(link).isApprox(free.linkPose(link), 1e-6)) << link;  // floats
  const Pose tip = rigid.linkPose("hand_index_3_link");
  const Pose free_tip = free.linkPose("hand_index_3_link");
  a->stepFor(0.5);
  b->stepFor(0.5);
  EXPECT_TRUE(rigid.linkPose("hand_index_3_link").isApprox(tip, 1e-6));
  // Where the joints move, the finger falls under gravity.
  EXPECT_GT((free.linkPose("hand_index_3_link").translation() - free_tip.translation()).norm(),
            1e-3);
  EXPECT_TRUE(rigid.joint("hand_index_1_joint").locked);
  EXPECT_FALSE(rigid.joint("hand_index_1_joint").moves());
  EXPECT_DOUBLE_EQ(rigid.jointPosition("hand_index_1_joint"), 0.6);
  EXPECT_DOUBLE_EQ(rigid.jointPosition("hand_index_3_joint"), 0.0);  // none given: at 0
  EXPECT_DOUBLE_EQ(rigid.jointVelocity("hand_index_2_joint"), 0.0);
  EXPECT_THAT(testing::errorOf([&] { rigid.resetJoint("hand_index_1_joint", 0); }),
              ::testing::HasSubstr("is locked at 0.6"));
  // A prismatic one too: the gripper's finger, 2 cm open.
  SceneDescription fingers;
  fingers.bodies.push_back(
      sceneBody("gripper", kRoot + "/robots/gripper/gripper.urdf", poseAt(0, 0, 0.5), true));
  fingers.bodies.back().joints = {{"gripper_left_finger_joint", 0.02}};
  const auto c = SceneModel(fingers).build();
  fingers.bodies.back().locked_joints = {"gripper_left_finger_joint"};
  const auto e = SceneModel(fingers).build();
  EXPECT_TRUE(e->body("gripper")
                  .linkPose("gripper_left_finger_link")
                  .isApprox(c->body("gripper").linkPose("gripper_left_finger_link"), 1e-6));
  locked.bodies.back().locked_joints = {"hand_thumb_9_joint"};
  EXPECT_THAT(testing::errorOf([&] { SceneModel(locked).build(); }),
              ::testing::HasSubstr("no joint 'hand_thumb_9_joint' to lock"));
  locked.bodies.back().locked_joints = {"hand_mount_joint"};
  EXPECT_THAT(testing::errorOf([&] { SceneModel(locked).build(); }),
              ::testing::HasSubstr("fixed already"));
}

}  // namespace
}  // namespace orangesim::sim
