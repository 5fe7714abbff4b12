// The sections scenario files share: physics (every solver setting), the judge, the hand, the
// camera (a field of view or focal lengths, a free pose needing both ends), and the grasp frame
// from two directions; bad values are errors naming the key.
#include "scenario/readers.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "core/units.h"
#include "testutil/error_of.h"

namespace orangesim::scenario {
namespace {

using ::testing::HasSubstr;

// Every solver setting of WorldSettings can be set from a scenario's physics section.
TEST(Readers, PhysicsSectionReadsTheSolverSettings) {
  const Config c = Config::parse(
      "{solver_residual: 1e-6, articulated_warm_start: 0.5, friction_warm_start: 0.25, "
      "torsional_warm_start: 1, damping_rest_speed: 0.001, response_reuse_tolerance: 0}",
      "physics.yaml");
  const sim::WorldSettings s = readPhysics(c);
  EXPECT_DOUBLE_EQ(s.solver_residual, 1e-6);
  EXPECT_DOUBLE_EQ(s.articulated_warm_start, 0.5);
  EXPECT_DOUBLE_EQ(s.friction_warm_start, 0.25);
  EXPECT_DOUBLE_EQ(s.torsional_warm_start, 1.0);
  EXPECT_DOUBLE_EQ(s.damping_rest_speed, 0.001);
  EXPECT_DOUBLE_EQ(s.response_reuse_tolerance, 0.0);
  EXPECT_THROW(readPhysics(Config::parse("{friction_warm_start: 2}", "p.yaml")), Error);
}

TEST(Readers, TheJudgeAndTheHandOverTheirDefaults) {
  const trial::JudgeSettings j =
      readJudge(Config::parse("{hold_time: 3, margin: 0.02}", "judge.yaml"));
  EXPECT_DOUBLE_EQ(j.hold_time, 3);
  EXPECT_DOUBLE_EQ(j.margin, 0.02);
  EXPECT_DOUBLE_EQ(j.slip_tolerance, trial::JudgeSettings{}.slip_tolerance);
  EXPECT_THAT(testing::errorOf([] { readJudge(Config::parse("{hold_time: 0}", "j.yaml")); }),
              HasSubstr("hold_time"));
  EXPECT_THAT(testing::errorOf([] { readJudge(Config::parse("{hold: 3}", "j.yaml")); }),
              HasSubstr("hold"));
  sim::HandSettings defaults;
  const sim::HandSettings h = readHand(Config::parse("{spring: 0.5}", "hand.yaml"), defaults);
  EXPECT_DOUBLE_EQ(h.spring, 0.5);
  EXPECT_DOUBLE_EQ(h.max_tension, defaults.max_tension);
}

TEST(Readers, CamerasFromAFieldOfViewOrFocalLengths) {
  const SceneCamera fov =
      readSceneCamera(Config::parse("{width: 320, height: 240, fov_deg: 90}", "c.yaml"));
  EXPECT_NEAR(fov.intrinsics.fx, 160, 1e-9);  // 90 degrees across 320 px
  EXPECT_FALSE(fov.position.has_value());
  const SceneCamera fx = readSceneCamera(Config::parse(
      "{width: 100, height: 80, fx: 120, position: [1, 0, 1], look_at: [0, 0, 0]}", "c.yaml"));
  EXPECT_DOUBLE_EQ(fx.intrinsics.fy, 120);  // fy defaults to fx
  EXPECT_DOUBLE_EQ(fx.intrinsics.cx, 50);
  ASSERT_TRUE(fx.look_at.has_value());
  EXPECT_THAT(
      testing::errorOf([] { readSceneCamera(Config::parse("{position: [1, 0, 1]}", "c.yaml")); }),
      HasSubstr("needs both position and look_at"));
}

TEST(Readers, AGraspFrameFromTwoDirectionsIsRightHanded) {
  const Eigen::Matrix3d r =
      frameFromAxes({0, 0, -2}, 0, {0.2, 1, 0.5}, 1, "grasp");  // approach x, closing y
  EXPECT_TRUE(r.col(0).isApprox(Eigen::Vector3d(0, 0, -1)));
  EXPECT_NEAR(r.col(1).dot(r.col(0)), 0, 1e-12);
  EXPECT_NEAR(r.determinant(), 1, 1e-12);
  const Eigen::Matrix3d hand = frameFromAxes({1, 0, 0}, 1, {0, 0, 1}, 0, "grasp");
  EXPECT_NEAR(hand.determinant(), 1, 1e-12);
  EXPECT_TRUE(hand.col(1).isApprox(Eigen::Vector3d(1, 0, 0)));
  EXPECT_THAT(testing::errorOf([] {
                frameFromAxes({0, 0, 1}, 0, {0, 0, 2}, 1, "grasp");
              }),
              HasSubstr("parallel"));
}

}  // namespace
}  // namespace orangesim::scenario

namespace orangesim::scenario {
namespace {

TEST(Readers, MorphologyOneScaleForEveryFingerOrOneAFinger) {
  const scene::Morphology all = readMorphology(
      Config::parse("{gripper: {pad_width: 0.03, stroke: 0.04}, hand: {phalanx_scale: 1.2, "
                    "fingers: 4, palm_width: 0.09}}",
                    "m.yaml"));
  EXPECT_DOUBLE_EQ(*all.gripper.pad_width, 0.03);
  EXPECT_DOUBLE_EQ(*all.gripper.stroke, 0.04);
  EXPECT_FALSE(all.gripper.pad_length);
  EXPECT_EQ(all.hand.phalanx_scale.size(), 5u);
  EXPECT_DOUBLE_EQ(all.hand.phalanx_scale.at("thumb"), 1.2);
  EXPECT_EQ(all.hand.fingers, 4);
  EXPECT_EQ(all.describe(),
            "gripper.pad_width=0.03 gripper.stroke=0.04 hand.phalanx_scale.index=1.2 "
            "hand.phalanx_scale.little=1.2 hand.phalanx_scale.middle=1.2 "
            "hand.phalanx_scale.ring=1.2 hand.phalanx_scale.thumb=1.2 hand.fingers=4 "
            "hand.palm_width=0.09");
  const scene::Morphology one =
      readMorphology(Config::parse("{hand: {phalanx_scale: {index: 0.8}}}", "m.yaml"));
  EXPECT_EQ(one.hand.phalanx_scale.size(), 1u);
  EXPECT_TRUE(readMorphology(Config::parse("{}", "m.yaml")).isDefault());
  EXPECT_THAT(testing::errorOf([] {
                readMorphology(Config::parse("{hand: {phalanx_scale: {pinky: 1}}}", "m.yaml"));
              }),
              HasSubstr("pinky"));
  EXPECT_THAT(
      testing::errorOf([] { readMorphology(Config::parse("{hand: {fingers: 6}}", "m.yaml")); }),
      HasSubstr("m.yaml: morphology hand.fingers = 6 is outside [2, 5]"));
  EXPECT_THAT(testing::errorOf(
                  [] { readMorphology(Config::parse("{gripper: {pad_widht: 1}}", "m.yaml")); }),
              HasSubstr("pad_widht"));
}

TEST(Readers, ObjectScaleAndPulleys) {
  EXPECT_DOUBLE_EQ(readObjectProperties(Config::parse("{scale: 1.5}", "o.yaml")).scale, 1.5);
  EXPECT_THROW(readObjectProperties(Config::parse("{scale: 0}", "o.yaml")), Error);
  const sim::HandSettings h = readHand(
      Config::parse("{pulley_radii: [0.01, 0.008, 0.006], pulley_scale: 0.5}", "h.yaml"), {});
  EXPECT_DOUBLE_EQ(h.pulley_radii[0], 0.005);
  EXPECT_DOUBLE_EQ(h.pulley_radii[2], 0.003);
  EXPECT_THROW(readHand(Config::parse("{pulley_radii: [0.01, 0.008]}", "h.yaml"), {}), Error);
  EXPECT_THROW(readHand(Config::parse("{max_tension: -1}", "h.yaml"), {}), Error);
}

}  // namespace
}  // namespace orangesim::scenario
