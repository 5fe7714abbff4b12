// A body built from a URDF: its links and joints by name, teleported joints, its mass and
// bounds, friction per link, and clear errors for names it does not have.
#include "sim/body.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include "core/error.h"
#include "sim/world.h"
#include "testutil/error_of.h"

namespace orangesim::sim {
namespace {

constexpr double kTurn = 1.0;  // rad, within the hinge's limits

// A 1 kg base and a 0.5 kg arm on a revolute joint about z, limited to +-1 rad.
UrdfFile armUrdf() {
  const std::string inertia = "<inertia ixx='0.01' ixy='0' ixz='0' iyy='0.01' iyz='0' izz='0.01'/>";
  return parseUrdf(
      "<robot name='arm'>"
      "<link name='base'><inertial><mass value='1'/>" +
          inertia +
          "</inertial>"
          "<collision><geometry><box size='0.2 0.2 0.1'/></geometry></collision></link>"
          "<link name='arm'><inertial><mass value='0.5'/>" +
          inertia +
          "</inertial>"
          "<collision><origin xyz='0.2 0 0'/><geometry><box size='0.4 0.05 0.05'/></geometry>"
          "</collision></link>"
          "<joint name='hinge' type='revolute'><parent link='base'/><child link='arm'/>"
          "<origin xyz='0 0 0.1'/><axis xyz='0 0 1'/>"
          "<limit lower='-1' upper='1' effort='10' velocity='1'/></joint></robot>",
      "arm.urdf");
}

TEST(Body, LinksJointsAndMassFromTheUrdf) {
  World world;
  Body& b = world.addBody(armUrdf(), poseAt(0, 0, 1), true, "arm");
  EXPECT_EQ(b.name(), "arm");
  EXPECT_TRUE(b.fixedBase());
  EXPECT_EQ(b.linkNames(), (std::vector<std::string>{"base", "arm"}));
  EXPECT_EQ(b.linkIndex("base"), -1);
  EXPECT_EQ(b.linkIndex("arm"), 0);
  const Joint& j = b.joint("hinge");
  EXPECT_EQ(j.type, JointType::kRevolute);
  EXPECT_DOUBLE_EQ(j.lower, -1);
  EXPECT_DOUBLE_EQ(j.upper, 1);
  EXPECT_NEAR(b.mass(), 1.5, 1e-9);
  EXPECT_NEAR(b.linkPose("base").translation().z(), 1.0, 1e-6);
}

TEST(Body, ScalingTheMassScalesEveryLinkAndItsInertia) {
  World world;
  Body& b = world.addBody(armUrdf(), poseAt(0, 0, 1), false, "arm");
  const double before = b.baseInertia().trace();
  b.scaleMass(2.0);
  EXPECT_NEAR(b.mass(), 3.0, 1e-6);
  EXPECT_NEAR(b.baseInertia().trace(), 2 * before, 1e-9);
}

TEST(Body, AResetJointMovesTheLinkAndItsBounds) {
  World world;
  Body& b = world.addBody(armUrdf(), poseAt(0, 0, 1), true, "arm");
  const Eigen::AlignedBox3d before = b.worldBounds();
  EXPECT_NEAR(before.max().x(), 0.4, 0.01);
  b.resetJoint("hinge", kTurn);
  EXPECT_NEAR(b.jointPosition("hinge"), kTurn, 1e-6);
  EXPECT_NEAR(b.jointVelocity("hinge"), 0, 1e-9);
  // Turned about z, the arm now points along +y.
  EXPECT_NEAR(b.worldBounds().max().y(), 0.4 * std::sin(kTurn) + 0.025 * std::cos(kTurn), 0.005);
  EXPECT_NEAR(b.lowestZ(), 0.95, 0.002);  // the base's underside, margin included
}

TEST(Body, FrictionIsSetPerLink) {
  World world;
  Body& b = world.addBody(armUrdf(), poseAt(0, 0, 1), true, "arm");
  b.setFriction(0, 0.3, 0.01, -1);
  EXPECT_FLOAT_EQ(b.collider(0)->getFriction(), 0.3f);
  EXPECT_FLOAT_EQ(b.collider(0)->getRollingFriction(), 0.01f);
  b.setLateralFriction(-1, 0.7);
  EXPECT_FLOAT_EQ(b.collider(-1)->getFriction(), 0.7f);
}

TEST(Body, UnknownNamesAreErrorsNamingThem) {
  World world;
  Body& b = world.addBody(armUrdf(), poseAt(0, 0, 1), true, "arm");
  EXPECT_THAT(testing::errorOf([&] { b.joint("elbow"); }), ::testing::HasSubstr("elbow"));
  EXPECT_THAT(testing::errorOf([&] { b.linkIndex("hand"); }), ::testing::HasSubstr("hand"));
}

}  // namespace
}  // namespace orangesim::sim
