#include "sim/world.h"

#include "sim/joint_controller.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/units.h"
#include "sim/mesh.h"
#include "testutil/temp_dir.h"

namespace orangesim::sim {
namespace {

// A free box of size (x, y, z) metres and `mass` kg with a uniform-density inertia.
UrdfFile boxUrdf(double x, double y, double z, double mass) {
  const double ixx = mass * (y * y + z * z) / 12, iyy = mass * (x * x + z * z) / 12,
               izz = mass * (x * x + y * y) / 12;
  const std::string xml = "<robot name='box'><link name='box'><inertial><mass value='" +
                          std::to_string(mass) + "'/><inertia ixx='" + std::to_string(ixx) +
                          "' ixy='0' ixz='0' iyy='" + std::to_string(iyy) + "' iyz='0' izz='" +
                          std::to_string(izz) + "'/></inertial><collision><geometry><box size='" +
                          std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) +
                          "'/></geometry></collision></link></robot>";
  return parseUrdf(xml, "box.urdf");
}

TEST(World, BoxSettlesOnTheTable) {
  World world;
  world.addStaticBox("table", {1.0, 1.0, 0.1}, poseAt(0, 0, -0.05));
  Body& box = world.addBody(boxUrdf(0.1, 0.1, 0.1, 0.5), poseAt(0, 0, 0.2), false, "box");
  world.stepFor(1.5);
  EXPECT_NEAR(box.linkPose("box").translation().z(), 0.05, 0.002);
  EXPECT_LT(box.baseLinearVelocity().norm(), 1e-3);
  const auto contacts = world.contacts("box", "table");
  ASSERT_FALSE(contacts.empty());
  double force = 0;
  for (const auto& c : contacts) force += c.normal_force;
  EXPECT_NEAR(force, 0.5 * 9.81, 0.2);  // the table carries the box's weight
}

// A turned hull's lowest point is its support point; its bounding box reaches lower. An
// octahedron of half-diagonal a turned 45 degrees about x has vertices a / sqrt(2) below its
// centre, while Bullet's box about it (the turned local box) reaches a * sqrt(2) down.
TEST(World, LowestPointOfATurnedHullIsItsSupportPoint) {
  testing::TempDir dir;
  const double a = 0.05;
  TriangleMesh octahedron;
  octahedron.vertices = {{a, 0, 0}, {-a, 0, 0}, {0, a, 0}, {0, -a, 0}, {0, 0, a}, {0, 0, -a}};
  octahedron.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                          {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  writeObj(dir / "octahedron.obj", {octahedron});
  const UrdfFile urdf = parseUrdf(
      "<robot name='o'><link name='o'><inertial><mass value='0.1'/><inertia ixx='1e-4' ixy='0' "
      "ixz='0' iyy='1e-4' iyz='0' izz='1e-4'/></inertial><collision><geometry><mesh filename='" +
          (dir / "octahedron.obj") + "'/></geometry></collision></link></robot>",
      dir / "o.urdf");
  World world;
  Pose pose = poseAt(0, 0, 0.5);
  pose.rotate(Eigen::AngleAxisd(kPi / 4, Eigen::Vector3d::UnitX()));
  const Body& body = world.addBody(urdf, pose, false, "o");
  const double margin = world.settings().collision_margin;
  EXPECT_NEAR(body.lowestZ(), 0.5 - a / std::sqrt(2.0) - margin, 1e-4);
  EXPECT_LT(body.worldBounds().min().z(), 0.5 - 1.2 * a);
}

// A box on a plane tilted by `deg` slides once tan(angle) exceeds the friction coefficient
// (Bullet multiplies the two coefficients: 0.5 x 1.0 here, so atan(0.5) = 26.57 deg).
double slideAfterOneSecond(double deg) {
  World world;
  const double a = deg * kPi / 180;
  Pose plane = Pose::Identity();
  plane.rotate(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()));
  world.addStaticBox("plane", {2.0, 1.0, 0.1}, plane * poseAt(0, 0, -0.05), 1.0);
  Body& box =
      world.addBody(boxUrdf(0.1, 0.1, 0.05, 0.3), plane * poseAt(0, 0, 0.0251), false, "box");
  box.setFriction(-1, 0.5, 0.0, 0.0);
  world.stepFor(0.2);  // settle the contact
  const Eigen::Vector3d start = box.linkPose("box").translation();
  world.stepFor(1.0);
  return (box.linkPose("box").translation() - start).norm();
}

TEST(World, SlidesAtTheCoulombAngle) {
  const double critical = std::atan(0.5) * 180 / kPi;
  EXPECT_LT(slideAfterOneSecond(critical - 2), 0.001);
  EXPECT_GT(slideAfterOneSecond(critical + 2), 0.05);
}

// A point-like bob on a massless-looking rod: small swings have period 2 pi sqrt(L / g).
TEST(World, PendulumPeriodMatchesTheory) {
  const std::string xml = R"(<robot name="pendulum">
    <link name="base"/>
    <link name="bob"><inertial><origin xyz="0 0 -0.5"/><mass value="1"/>
      <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial></link>
    <joint name="hinge" type="continuous"><parent link="base"/><child link="bob"/><axis xyz="0 1 0"/>
      <origin xyz="0 0 1" rpy="0 0 0"/><limit effort="10" velocity="10"/></joint>
  </robot>)";
  World world;
  Body& p = world.addBody(parseUrdf(xml, "pendulum.urdf"), Pose::Identity(), true, "pendulum");
  p.resetJoint("hinge", 0.05);
  // Time between two successive downward zero crossings of the angle.
  double previous = p.jointPosition("hinge"), first = -1, period = -1;
  while (world.time() < 5 && period < 0) {
    world.step();
    const double q = p.jointPosition("hinge");
    if (previous > 0 && q <= 0) {
      if (first < 0) {
        first = world.time();
      } else {
        period = world.time() - first;
      }
    }
    previous = q;
  }
  EXPECT_NEAR(period, 2 * kPi * std::sqrt(0.5 / 9.81), 2 * world.settings().time_step);
  // The bob hangs 0.5 m below the hinge: the link frame is at the hinge.
  EXPECT_NEAR(p.linkPose("bob").translation().z(), 1.0, 1e-6);
}

// A 0.2 kg carriage on a vertical prismatic joint limited to [-0.1, 0.05] m.
UrdfFile sliderUrdf() {
  return parseUrdf(R"(<robot name="slider">
    <link name="base"/>
    <link name="carriage"><inertial><mass value="0.2"/>
      <inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
    <joint name="lift" type="prismatic"><parent link="base"/><child link="carriage"/><axis xyz="0 0 1"/>
      <limit lower="-0.1" upper="0.05" effort="100" velocity="1"/></joint>
  </robot>)",
                   "slider.urdf");
}

TEST(World, PrismaticJointStopsAtItsLimit) {
  World world;
  Body& s = world.addBody(sliderUrdf(), Pose::Identity(), true, "slider");
  world.stepFor(1.0);  // falls under gravity onto the lower limit
  EXPECT_NEAR(s.jointPosition("lift"), -0.1, 0.005);
  EXPECT_EQ(s.joint("lift").type, JointType::kPrismatic);
  EXPECT_DOUBLE_EQ(s.joint("lift").effort, 100);
}

// Without gravity and pushed up at 2 m/s, the carriage stops at the upper bound and stays there
// (a limit's rows exist only at a bound, one for each side).
TEST(World, PrismaticJointStopsAtItsUpperLimit) {
  WorldSettings settings;
  settings.gravity = {0, 0, 0};
  World world(settings);
  Body& s = world.addBody(sliderUrdf(), Pose::Identity(), true, "slider");
  s.resetJoint("lift", 0.0, 2.0);
  world.stepFor(0.5);
  EXPECT_NEAR(s.jointPosition("lift"), 0.05, 0.002);
  EXPECT_NEAR(s.jointVelocity("lift"), 0.0, 1e-3);
}

// A wheel spinning on a damped axle slows as I * dw/dt = -d * w: w(t) = w0 * exp(-d t / I).
// While a controller's servo drives the joint its damping row is out of the solver; the row must
// be back once the servo lets go.
TEST(World, JointDampingDecaysAsTheUrdfSaysAndReturnsAfterAServo) {
  const std::string xml = R"(<robot name="wheel">
    <link name="base"/>
    <link name="rim"><inertial><mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.02"/></inertial></link>
    <joint name="axle" type="continuous"><parent link="base"/><child link="rim"/><axis xyz="0 0 1"/>
      <limit effort="10" velocity="100"/><dynamics damping="0.01"/></joint>
  </robot>)";
  WorldSettings settings;
  settings.gravity = {0, 0, 0};
  World world(settings);
  Body& w = world.addBody(parseUrdf(xml, "wheel.urdf"), Pose::Identity(), true, "wheel");
  w.resetJoint("axle", 0.0, 10.0);
  world.stepFor(1.0);
  EXPECT_NEAR(w.jointVelocity("axle"), 10.0 * std::exp(-0.01 * 1.0 / 0.02), 0.05);
  {
    JointPositionController servo(world, w, {"axle"}, 20.0);
    servo.setTarget("axle", w.jointPosition("axle") + 100.0);  // far: runs at the velocity limit
    world.stepFor(0.5);
    EXPECT_NEAR(w.jointVelocity("axle"), 100.0, 0.01);
  }
  // The servo is gone: the damping is back.
  const double v0 = w.jointVelocity("axle");
  world.stepFor(1.0);
  EXPECT_NEAR(w.jointVelocity("axle"), v0 * std::exp(-0.01 * 1.0 / 0.02), 0.5);
}

TEST(World, BlowUpIsASimulationErrorNamingTheBody) {
  WorldSettings settings;
  settings.max_linear_speed = 2.0;
  World world(settings);
  world.addBody(boxUrdf(0.1, 0.1, 0.1, 0.5), poseAt(0, 0, 5), false, "falling_box");
  try {
    world.stepFor(2.0);  // free fall passes 2 m/s after 0.2 s
    FAIL() << "expected a simulation error";
  } catch (const SimulationError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("'falling_box' moves at"));
  }
}

// Two 10 cm boxes whose faces are 2 cm apart, then overlapping by 1 cm, nothing stepped: the
// query gives the gap, negative for the overlap, and nothing beyond its reach.
TEST(World, NearestDistanceBetweenBodiesAsTheyStand) {
  World world;
  world.addBody(boxUrdf(0.1, 0.1, 0.1, 0.5), poseAt(0, 0, 1), true, "a");
  world.addBody(boxUrdf(0.1, 0.1, 0.1, 0.5), poseAt(0.12, 0, 1), true, "b");
  world.addBody(boxUrdf(0.1, 0.1, 0.1, 0.5), poseAt(0.09, 0, 2), true, "c");
  world.addBody(boxUrdf(0.1, 0.1, 0.1, 0.5), poseAt(0, 0, 2), true, "d");
  const auto gap = world.nearestDistance("a", "b", 0.05);
  ASSERT_TRUE(gap.has_value());
  EXPECT_NEAR(*gap, 0.02, 0.003);  // the shapes' 1 mm collision margins aside
  EXPECT_FALSE(world.nearestDistance("a", "b", 0.01).has_value());
  const auto overlap = world.nearestDistance("c", "d", 0.01);
  ASSERT_TRUE(overlap.has_value());
  EXPECT_NEAR(*overlap, -0.01, 0.003);
  EXPECT_FALSE(world.nearestDistance("a", "c", 0.5).has_value());  // 0.9 m apart
}

TEST(World, UnknownNamesAreErrors) {
  World world;
  Body& b = world.addBody(boxUrdf(0.1, 0.1, 0.1, 0.5), poseAt(0, 0, 1), false, "b");
  EXPECT_THROW(b.linkIndex("nope"), Error);
  EXPECT_THROW(b.joint("nope"), Error);
  EXPECT_THROW(world.body("nope"), Error);
  EXPECT_THROW(world.addBody(boxUrdf(0.1, 0.1, 0.1, 0.5), poseAt(0, 0, 1), false, "b"), Error);
}

}  // namespace
}  // namespace orangesim::sim
