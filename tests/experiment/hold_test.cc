// Scripted holds with the real contact physics: what must hold holds, what Coulomb says must slip
// slips, and broken scenario files say what is wrong.
#include "experiment/hold.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "experiment/scenario_io.h"
#include "testutil/temp_dir.h"

namespace orangesim::experiment {
namespace {

const std::string kRoot = ORANGESIM_SOURCE_DIR;

HoldScenario scenario(const std::string& name) {
  return loadHoldScenario(kRoot + "/experiments/hold/" + name + ".yaml", kRoot);
}

class GripperHold : public ::testing::TestWithParam<const char*> {};

TEST_P(GripperHold, HoldsForTenSeconds) {
  const HoldRecord r = runHold(scenario(GetParam()), kRoot);
  EXPECT_TRUE(r.held) << r.reason << ": " << r.detail;
  EXPECT_EQ(r.reason, "held");
  EXPECT_NEAR(r.held_for, 10.0, 0.01);
  EXPECT_LT(r.slip, 0.005);
  EXPECT_GT(r.lift_height, 0.15);
  EXPECT_GT(r.grip_force, 5.0);
  EXPECT_LE(r.commanded_force, 16.0 + 1e-3);  // never more than the finger motors' limit
}

INSTANTIATE_TEST_SUITE_P(YcbObjects, GripperHold,
                         ::testing::Values("chips_can_gripper", "cracker_box_gripper",
                                           "pear_gripper", "mug_gripper", "foam_brick_gripper"));

// The underactuated hand: no motor per joint, the tendons close the fingers around the object.
class HandHold : public ::testing::TestWithParam<const char*> {};

TEST_P(HandHold, HoldsForTenSeconds) {
  const HoldRecord r = runHold(scenario(GetParam()), kRoot);
  EXPECT_TRUE(r.held) << r.reason << ": " << r.detail;
  EXPECT_NEAR(r.held_for, 10.0, 0.01);
  EXPECT_LT(r.slip, 0.01);
  EXPECT_GT(r.lift_height, 0.15);
  EXPECT_GT(r.mean_contacts, 2.0);  // several phalanges touch
}

INSTANTIATE_TEST_SUITE_P(YcbObjects, HandHold,
                         ::testing::Values("chips_can_hand", "cracker_box_hand", "pear_hand",
                                           "mug_hand", "foam_brick_hand"));

// 2 mu F >= m g: the 205 g can needs mu >= 0.063 with 16 N per finger; at mu = 0.02 it must slip.
TEST(HoldPhysics, NearZeroFrictionLetsTheCanSlip) {
  HoldScenario s = scenario("chips_can_gripper");
  s.object_friction = 0.02;
  const HoldRecord r = runHold(s, kRoot);
  EXPECT_FALSE(r.held);
  EXPECT_EQ(r.reason, "slipped") << r.detail;
}

// Just above the Coulomb limit the same grasp holds.
TEST(HoldPhysics, FrictionAboveTheCoulombLimitHolds) {
  HoldScenario s = scenario("chips_can_gripper");
  s.object_friction = 0.08;  // 2 * 0.08 * 16 N = 2.56 N > 2.01 N
  const HoldRecord r = runHold(s, kRoot);
  EXPECT_TRUE(r.held) << r.reason << ": " << r.detail;
}

TEST(HoldPhysics, SameScenarioSameRecord) {
  const HoldRecord a = runHold(scenario("pear_gripper"), kRoot);
  const HoldRecord b = runHold(scenario("pear_gripper"), kRoot);
  EXPECT_EQ(a.held, b.held);
  EXPECT_DOUBLE_EQ(a.slip, b.slip);
  EXPECT_DOUBLE_EQ(a.grip_force, b.grip_force);
  EXPECT_DOUBLE_EQ(a.lift_height, b.lift_height);
}

// The scenario overrides the URDFs' <contact> per link: pads of 0.01 against the can's 0.5
// (Bullet multiplies them) leave μ = 0.005, far below Coulomb's 0.063, and the can slips.
TEST(HoldScenarioFile, PerLinkContactOverridesReachTheWorld) {
  testing::TempDir dir;
  const std::string grasp =
      "object: 001_chips_can\nobject_position: [0.6, 0]\neffector: gripper\n"
      "grasp: {position: [0.6, 0.0, 0.85], approach: [0, 0, -1], axis: [0, 1, 0]}\n"
      "motion: {opening: 0.045}\n";
  testing::writeFile(dir / "slippery.yaml",
                     grasp +
                         "contacts:\n  effector/gripper_left_finger_link: {lateral: 0.01}\n"
                         "  effector/gripper_right_finger_link: {lateral: 0.01, spinning: 0}\n");
  const HoldScenario s = loadHoldScenario(dir / "slippery.yaml", kRoot);
  EXPECT_DOUBLE_EQ(s.contacts.at("effector").at("gripper_left_finger_link").lateral, 0.01);
  EXPECT_DOUBLE_EQ(s.contacts.at("effector").at("gripper_left_finger_link").rolling, -1);
  const HoldRecord r = runHold(s, kRoot);
  EXPECT_FALSE(r.held);
  EXPECT_EQ(r.reason, "slipped") << r.detail;

  testing::writeFile(dir / "typo.yaml",
                     grasp + "contacts:\n  effector/no_such_link: {lateral: 1}\n");
  try {
    runHold(loadHoldScenario(dir / "typo.yaml", kRoot), kRoot);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("no link 'no_such_link'"));
  }
  testing::writeFile(dir / "badbody.yaml", grasp + "contacts:\n  table: {lateral: 1}\n");
  EXPECT_THROW(loadHoldScenario(dir / "badbody.yaml", kRoot), Error);
}

// Warm-started spinning and rolling rows (the default) let the free gripper's hold of the can
// converge in a few iterations a step instead of running into the 50-iteration cap.
TEST(HoldPhysics, TorsionalWarmStartingConverges) {
  HoldScenario s = scenario("chips_can_gripper");
  s.physics.torsional_warm_start = 0.0;
  const HoldRecord cold = runHold(s, kRoot);
  s.physics.torsional_warm_start = 1.0;
  const HoldRecord warm = runHold(s, kRoot);
  EXPECT_TRUE(cold.held);
  EXPECT_TRUE(warm.held) << warm.reason << ": " << warm.detail;
  EXPECT_GT(cold.solver_iterations, 30);
  EXPECT_LT(warm.solver_iterations, 12);
}

// Every solver setting of WorldSettings can be set from a scenario's physics section.
TEST(HoldScenarioFile, PhysicsSectionReadsTheSolverSettings) {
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

TEST(HoldScenarioFile, ErrorsNameTheKey) {
  testing::TempDir dir;
  testing::writeFile(dir / "bad.yaml",
                     "object: 001_chips_can\nobject_position: [0.6, 0]\neffector: claw\n");
  try {
    loadHoldScenario(dir / "bad.yaml", kRoot);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("unknown end effector 'claw'"));
  }
  testing::writeFile(dir / "bad2.yaml",
                     "object: 999_nothing\nobject_position: [0.6, 0]\neffector: gripper\ngrasp: "
                     "{position: [0, 0, 1], "
                     "approach: [0, 0, -1], axis: [0, 1, 0]}\n");
  EXPECT_THROW(loadHoldScenario(dir / "bad2.yaml", kRoot), Error);
  testing::writeFile(dir / "bad3.yaml",
                     "object: 001_chips_can\nobject_position: [0.6, 0]\neffector: gripper\ngrasp: "
                     "{position: [0, 0, 1], "
                     "approach: [0, 0, -1], axis: [0, 0, 1]}\n");
  try {
    loadHoldScenario(dir / "bad3.yaml", kRoot);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("parallel"));
  }
}

}  // namespace
}  // namespace orangesim::experiment
