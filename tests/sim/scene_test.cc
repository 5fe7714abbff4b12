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

}  // namespace
}  // namespace orangesim::sim
