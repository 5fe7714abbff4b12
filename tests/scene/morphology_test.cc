// Morphology variants of the shipped effectors and scaled objects: each is a URDF that passes
// urdfdom's check_urdf and loads, its links changed as asked and nothing else; equal variants
// share a file; values out of range are refused by name.
#include "scene/morphology.h"

#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/text_file.h"
#include "scene/free_effector.h"
#include "scene/robot_model.h"
#include "scene/robot_scene.h"
#include "sim/urdf_loader.h"
#include "sim/world.h"

namespace orangesim::scene {
namespace {

namespace fs = std::filesystem;
const std::string kRoot = ORANGESIM_SOURCE_DIR;

std::string variantsDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("orangesim_morphology_" + name);
  fs::remove_all(dir);
  return dir.string();
}

void expectValidUrdf(const std::string& path) {
  EXPECT_EQ(std::system(("check_urdf '" + path + "' > /dev/null 2>&1").c_str()), 0) << path;
  sim::World world;
  EXPECT_NO_THROW(world.addBody(sim::loadUrdf(path), Pose::Identity(), true, "variant")) << path;
  EXPECT_NO_THROW(world.stepFor(0.02)) << path;
}

// The x of a link's frame in the hand's frame at zero joint angles (all joints about z).
double tipReach(const sim::UrdfFile& u, const std::string& finger) {
  double x = 0;
  for (int k = 1; k <= 3; ++k)
    x += u.model->getJoint("hand_" + finger + "_" + std::to_string(k) + "_joint")
             ->parent_to_joint_origin_transform.position.x;
  const auto& box = static_cast<const urdf::Box&>(
      *u.model->getLink("hand_" + finger + "_3_link")->collision->geometry);
  return x + box.dim.x;
}

TEST(Morphology, TheDefaultIsTheShippedFile) {
  const std::string hand = effectorModel(Effector::kHand, kRoot).urdf;
  Morphology m;
  EXPECT_TRUE(m.isDefault());
  m.hand.phalanx_scale["index"] = 1.0;
  EXPECT_TRUE(m.isDefault());
  const std::string dir = variantsDir("default");
  EXPECT_EQ(morphologyVariant(hand, m, dir), hand);
  EXPECT_FALSE(fs::exists(dir));
}

// A morphology that names the shipped values makes a file of its own whose physics is the shipped
// model's to the last bit: a sweep's point at the shipped values is the shipped experiment.
TEST(Morphology, TheShippedValuesGiveTheShippedNumbers) {
  Morphology m;
  m.gripper.pad_width = 0.05;
  m.gripper.pad_length = 0.11;
  m.gripper.stroke = 0.045;
  m.hand.palm_width = 0.085;
  for (const std::string& f : handFingers()) m.hand.phalanx_scale[f] = 1.0;
  const std::string path = morphologyVariant(RobotModel::urdfPath(kRoot), m, variantsDir("same"));
  ASSERT_NE(path, RobotModel::urdfPath(kRoot));
  const sim::UrdfFile shipped = sim::loadUrdf(RobotModel::urdfPath(kRoot)), u = sim::loadUrdf(path);
  ASSERT_EQ(u.model->links_.size(), shipped.model->links_.size());
  for (const auto& [name, link] : shipped.model->links_) {
    if (!link->inertial) continue;
    const auto& a = *link->inertial;
    const auto& b = *u.model->getLink(name)->inertial;
    EXPECT_EQ(a.mass, b.mass) << name;
    EXPECT_EQ(a.ixx, b.ixx) << name;
    EXPECT_EQ(a.izz, b.izz) << name;
    EXPECT_EQ(a.origin.position.x, b.origin.position.x) << name;
  }
  for (const auto& [name, joint] : shipped.model->joints_) {
    const auto& a = joint->parent_to_joint_origin_transform.position;
    const auto& b = u.model->getJoint(name)->parent_to_joint_origin_transform.position;
    EXPECT_TRUE(a.x == b.x && a.y == b.y && a.z == b.z) << name;
  }
}

TEST(Morphology, LongerPhalangesReachFurtherAndWeighMore) {
  const std::string hand = effectorModel(Effector::kHand, kRoot).urdf;
  const std::string dir = variantsDir("phalanges");
  const sim::UrdfFile shipped = sim::loadUrdf(hand);
  for (double scale : {0.8, 1.2}) {
    Morphology m;
    for (const std::string& f : handFingers()) m.hand.phalanx_scale[f] = scale;
    const std::string path = morphologyVariant(hand, m, dir);
    expectValidUrdf(path);
    const sim::UrdfFile u = sim::loadUrdf(path);
    const double base =
        shipped.model->getJoint("hand_index_1_joint")->parent_to_joint_origin_transform.position.x;
    EXPECT_NEAR(tipReach(u, "index") - base, scale * (tipReach(shipped, "index") - base), 1e-9);
    EXPECT_NEAR(u.model->getLink("hand_index_1_link")->inertial->mass,
                scale * shipped.model->getLink("hand_index_1_link")->inertial->mass, 1e-12);
    EXPECT_NE(readTextFile(path).find("morphology hand.phalanx_scale.index="), std::string::npos);
  }
}

TEST(Morphology, FewerFingersAndAWiderPalm) {
  const std::string hand = RobotModel::urdfPath(kRoot);  // the robot holds the hand too
  const std::string dir = variantsDir("fingers");
  for (int fingers : {2, 3, 4}) {
    Morphology m;
    m.hand.fingers = fingers;
    m.hand.palm_width = 0.1;
    const std::string path = morphologyVariant(hand, m, dir);
    expectValidUrdf(path);
    const sim::UrdfFile u = sim::loadUrdf(path);
    EXPECT_EQ(u.model->getLink("hand_little_1_link") != nullptr, fingers >= 5);
    EXPECT_EQ(u.model->getLink("hand_ring_3_link") != nullptr, fingers >= 4);
    EXPECT_EQ(u.model->getLink("hand_middle_1_link") != nullptr, fingers >= 3);
    EXPECT_TRUE(u.model->getLink("hand_thumb_2_link") && u.model->getLink("hand_index_3_link"));
    EXPECT_NEAR(
        u.model->getJoint("hand_index_1_joint")->parent_to_joint_origin_transform.position.z,
        0.03 * 0.1 / 0.085, 1e-9);
    EXPECT_NO_THROW(RobotModel(sim::loadUrdf(path)));  // the arms' chains are whole
  }
}

TEST(Morphology, GripperPadsAndStroke) {
  const std::string gripper = effectorModel(Effector::kGripper, kRoot).urdf;
  Morphology m;
  m.gripper.pad_width = 0.03;
  m.gripper.pad_length = 0.08;
  m.gripper.stroke = 0.02;
  const std::string path = morphologyVariant(gripper, m, variantsDir("gripper"));
  expectValidUrdf(path);
  const sim::UrdfFile u = sim::loadUrdf(path);
  const auto pad = u.model->getLink("gripper_left_finger_link");
  const auto& box = static_cast<const urdf::Box&>(*pad->collision->geometry);
  EXPECT_NEAR(box.dim.z, 0.03, 1e-12);
  EXPECT_NEAR(box.dim.x, 0.08, 1e-12);
  EXPECT_NEAR(pad->inertial->mass, 0.11 * (0.03 / 0.05) * (0.08 / 0.11), 1e-12);
  EXPECT_DOUBLE_EQ(u.model->getJoint(kRightFingerJoint)->limits->upper, 0.02);
  // On the robot, the stroke is what the trial may open.
  Morphology stroke;
  stroke.gripper.stroke = 0.03;
  const RobotModel robot(
      sim::loadUrdf(morphologyVariant(RobotModel::urdfPath(kRoot), stroke, variantsDir("stroke"))));
  EXPECT_DOUBLE_EQ(robot.gripperStroke(), 0.03);
  EXPECT_DOUBLE_EQ(RobotModel(kRoot).gripperStroke(), kGripperStroke);
}

TEST(Morphology, EqualVariantsShareAFileAndOthersDoNot) {
  const std::string hand = effectorModel(Effector::kHand, kRoot).urdf;
  const std::string dir = variantsDir("digest");
  Morphology a, b;
  a.hand.fingers = b.hand.fingers = 4;
  EXPECT_EQ(morphologyVariant(hand, a, dir), morphologyVariant(hand, b, dir));
  b.hand.fingers = 3;
  EXPECT_NE(morphologyVariant(hand, a, dir), morphologyVariant(hand, b, dir));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 2);
}

TEST(Morphology, ValuesOutOfRangeAreRefusedByName) {
  auto message = [](const Morphology& m) {
    try {
      checkMorphology(m);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  Morphology m;
  m.hand.fingers = 1;
  EXPECT_NE(message(m).find("hand.fingers = 1 is outside [2, 5]"), std::string::npos);
  m = {};
  m.hand.phalanx_scale["pinky"] = 1.1;
  EXPECT_NE(message(m).find("no finger 'pinky'"), std::string::npos);
  m = {};
  m.gripper.pad_width = -0.01;
  EXPECT_NE(message(m).find("gripper.pad_width"), std::string::npos);
}

TEST(Morphology, AScaledObjectHasTheSameDensity) {
  const std::string mug = objectUrdfPath(kRoot, "025_mug");
  const std::string path = scaledObjectVariant(mug, 1.25, variantsDir("object"));
  expectValidUrdf(path);
  const sim::UrdfFile shipped = sim::loadUrdf(mug), u = sim::loadUrdf(path);
  EXPECT_NEAR(u.model->getRoot()->inertial->mass,
              shipped.model->getRoot()->inertial->mass * 1.25 * 1.25 * 1.25, 1e-12);
  sim::World world;
  const sim::Body& a = world.addBody(shipped, Pose::Identity(), true, "a");
  const sim::Body& b = world.addBody(u, Pose::Identity(), true, "b");
  EXPECT_NEAR(b.mass() / a.mass(), 1.953125, 1e-6);  // Bullet keeps masses in float
  EXPECT_EQ(scaledObjectVariant(mug, 1.0, "/nonexistent"), mug);
  EXPECT_THROW(scaledObjectVariant(mug, 10.0, variantsDir("object")), Error);
}

}  // namespace
}  // namespace orangesim::scene
