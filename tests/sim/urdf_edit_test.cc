// Editing a URDF's XML: scaling, stretching and resizing a link carries its mass and inertia
// along, joint origins follow, subtrees go whole, and a bad edit names what it could not change.
#include "sim/urdf_edit.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "sim/urdf_loader.h"

namespace orangesim::sim {
namespace {

// A base with a box arm (0.1 x 0.02 x 0.04 m, 0.2 kg, centred 5 cm out) and a tip below it.
const char* kArm = R"(<robot name="arm">
  <link name="base"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="arm"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="0" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="arm">
    <inertial><origin xyz="0.05 0 0"/><mass value="0.2"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <visual><origin xyz="0.05 0 0"/><geometry><box size="0.1 0.02 0.04"/></geometry></visual>
    <collision><origin xyz="0.05 0 0"/><geometry><box size="0.1 0.02 0.04"/></geometry></collision>
  </link>
  <joint name="wrist" type="revolute"><parent link="arm"/><child link="tip"/>
    <origin xyz="0.1 0 0"/><axis xyz="0 0 1"/><limit lower="0" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="tip">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial>
    <collision><geometry><cylinder radius="0.01" length="0.02"/></geometry></collision>
  </link>
</robot>)";

TEST(UrdfEdit, StretchingALinkKeepsItsBoxMassAndInertiaTogether) {
  UrdfEditor e(kArm, "/tmp/arm.urdf");
  e.stretchLinkX("arm", 1.5);
  const UrdfFile u = parseUrdf(e.xml(), "/tmp/arm.urdf");
  const auto arm = u.model->getLink("arm");
  const auto& box = static_cast<const urdf::Box&>(*arm->collision->geometry);
  EXPECT_NEAR(box.dim.x, 0.15, 1e-12);
  EXPECT_NEAR(box.dim.y, 0.02, 1e-12);
  EXPECT_NEAR(arm->inertial->mass, 0.3, 1e-12);  // the same material, half as long again
  EXPECT_NEAR(arm->inertial->origin.position.x, 0.075, 1e-12);
  EXPECT_NEAR(arm->inertial->izz, 0.3 * (0.15 * 0.15 + 0.02 * 0.02) / 12, 1e-15);
  EXPECT_NEAR(arm->inertial->ixx, 0.3 * (0.02 * 0.02 + 0.04 * 0.04) / 12, 1e-15);
  // The tip moves with the arm's end; the shoulder stays.
  EXPECT_NEAR(u.model->getJoint("wrist")->parent_to_joint_origin_transform.position.x, 0.15, 1e-12);
  EXPECT_NEAR(u.model->getJoint("shoulder")->parent_to_joint_origin_transform.position.z, 0.1,
              1e-12);
}

TEST(UrdfEdit, ScalingALinkScalesEveryShapeWithTheSameDensity) {
  UrdfEditor e(kArm, "/tmp/arm.urdf");
  e.scaleLink("tip", 2.0);
  e.scaleLink("arm", 0.5);
  const UrdfFile u = parseUrdf(e.xml(), "/tmp/arm.urdf");
  const auto tip = u.model->getLink("tip");
  const auto& cylinder = static_cast<const urdf::Cylinder&>(*tip->collision->geometry);
  EXPECT_NEAR(cylinder.radius, 0.02, 1e-12);
  EXPECT_NEAR(cylinder.length, 0.04, 1e-12);
  EXPECT_NEAR(tip->inertial->mass, 0.4, 1e-12);   // 2^3
  EXPECT_NEAR(tip->inertial->ixx, 32e-5, 1e-15);  // 2^5
  EXPECT_NEAR(u.model->getLink("arm")->inertial->mass, 0.025, 1e-12);
  EXPECT_NEAR(u.model->getJoint("wrist")->parent_to_joint_origin_transform.position.x, 0.05, 1e-12);
}

TEST(UrdfEdit, ResizingABoxAndTheJointsLimit) {
  UrdfEditor e(kArm, "/tmp/arm.urdf");
  EXPECT_DOUBLE_EQ(e.resizeBox("arm", 2, 0.08), 0.04);
  EXPECT_DOUBLE_EQ(e.boxSize("arm", 2), 0.08);
  e.setJointUpper("shoulder", 0.5);
  e.scaleJointOrigin("shoulder", Eigen::Vector3d(1, 1, 3));
  const UrdfFile u = parseUrdf(e.xml(), "/tmp/arm.urdf");
  EXPECT_NEAR(u.model->getLink("arm")->inertial->mass, 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(u.model->getJoint("shoulder")->limits->upper, 0.5);
  EXPECT_NEAR(u.model->getJoint("shoulder")->parent_to_joint_origin_transform.position.z, 0.3,
              1e-12);
}

TEST(UrdfEdit, RemovingALinkRemovesEverythingBelowIt) {
  UrdfEditor e(kArm, "/tmp/arm.urdf");
  e.removeSubtree("arm");
  EXPECT_FALSE(e.hasLink("arm"));
  EXPECT_FALSE(e.hasLink("tip"));
  EXPECT_FALSE(e.hasJoint("wrist"));
  EXPECT_FALSE(e.hasJoint("shoulder"));
  EXPECT_TRUE(e.hasLink("base"));
  EXPECT_EQ(parseUrdf(e.xml(), "/tmp/arm.urdf").model->links_.size(), 1u);
}

TEST(UrdfEdit, ABadEditNamesTheFileAndTheLink) {
  UrdfEditor e(kArm, "/tmp/arm.urdf");
  auto message = [](auto&& edit) {
    try {
      edit();
    } catch (const Error& err) {
      return std::string(err.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([&] { e.stretchLinkX("tip", 2); }).find("link 'tip' is not one unrotated box"),
            std::string::npos);
  EXPECT_NE(message([&] { e.scaleLink("elbow", 2); }).find("/tmp/arm.urdf: no link 'elbow'"),
            std::string::npos);
  EXPECT_NE(message([&] { e.removeSubtree("base"); }).find("is the root"), std::string::npos);
  EXPECT_NE(message([&] { e.setJointUpper("shoulder", -1); }).find("not above its lower limit"),
            std::string::npos);
  EXPECT_NE(message([&] { e.scaleLink("arm", 0); }).find("not positive"), std::string::npos);
  EXPECT_THROW(UrdfEditor("<robot", "/tmp/x.urdf"), Error);
  EXPECT_THROW(UrdfEditor("<model/>", "/tmp/x.urdf"), Error);
}

TEST(UrdfEdit, RelativeMeshesBecomeAbsoluteSoTheVariantCanLiveAnywhere) {
  UrdfEditor e(
      "<robot name='m'><link name='a'><visual><geometry><mesh filename='meshes/a.obj'/>"
      "</geometry></visual></link></robot>",
      "/data/models/m.urdf");
  e.scaleLink("a", 2);
  EXPECT_NE(e.xml().find("filename=\"/data/models/meshes/a.obj\""), std::string::npos) << e.xml();
  EXPECT_NE(e.xml().find("scale=\"2 2 2\""), std::string::npos) << e.xml();
}

}  // namespace
}  // namespace orangesim::sim
