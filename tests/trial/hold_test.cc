// Scripted holds with the real contact physics: what must hold holds, what Coulomb says must slip
// slips, and the same scenario gives the same record.
#include "trial/hold.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "scenario/hold_file.h"
#include "testutil/temp_dir.h"

namespace orangesim::trial {
namespace {

using scenario::loadHoldScenario;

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

// The object's mass as a sweep sets it (object_properties): the brick at friction 0.02 hangs on
// (Coulomb: its 28 g need 0.009 under 32 N of grip); five times heavier it needs 0.043, and slips.
TEST(ObjectProperties, AHeavierObjectSlipperierPadsOrAWeakerGripSlipWhereTheLightOneHolds) {
  const std::string brick = kRoot + "/experiments/hold/foam_brick_gripper.yaml";
  const std::vector<ConfigOverride> low = {{"object_friction", "0.02"}, {"judge.hold_time", "1"}};
  EXPECT_TRUE(runHold(loadHoldScenario(brick, kRoot, low), kRoot).held);
  std::vector<ConfigOverride> heavy = low;
  heavy.push_back({"object_properties.mass_scale", "5"});
  const HoldScenario s = loadHoldScenario(brick, kRoot, heavy);
  EXPECT_DOUBLE_EQ(s.object_properties.mass_scale, 5.0);
  const HoldRecord r = runHold(s, kRoot);
  EXPECT_FALSE(r.held) << r.detail;
  // The pads' friction multiplies the object's: at 0.2 the contact's is 0.004, and it slips.
  std::vector<ConfigOverride> pads = low;
  pads.push_back({"effector_friction", "0.2"});
  EXPECT_FALSE(runHold(loadHoldScenario(brick, kRoot, pads), kRoot).held);
  // A weaker grip: 2 N a finger at 0.05 carries 0.2 N against the brick's 0.27 N weight.
  std::vector<ConfigOverride> weak = {{"object_friction", "0.05"}, {"judge.hold_time", "1"}};
  EXPECT_TRUE(runHold(loadHoldScenario(brick, kRoot, weak), kRoot).held);
  weak.push_back({"gripper_force", "2"});
  EXPECT_FALSE(runHold(loadHoldScenario(brick, kRoot, weak), kRoot).held);
  // The same mass given in kilograms.
  std::vector<ConfigOverride> kg = low;
  kg.push_back({"object_properties.mass", "0.14"});
  EXPECT_FALSE(runHold(loadHoldScenario(brick, kRoot, kg), kRoot).held);
}

}  // namespace
}  // namespace orangesim::trial
