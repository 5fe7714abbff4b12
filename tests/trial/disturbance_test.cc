#include "trial/disturbance.h"

#include <gtest/gtest.h>

#include "scenario/hold_file.h"
#include "trial/hold.h"

namespace orangesim::trial {
namespace {

const std::string kRoot = ORANGESIM_SOURCE_DIR;

// The free gripper's hold of the foam brick (28 g, about 32 N of grip), held 1 s, then shaken
// and pulled.
HoldRecord disturbedBrick(double friction) {
  const HoldScenario s =
      scenario::loadHoldScenario(kRoot + "/experiments/hold/foam_brick_gripper.yaml", kRoot,
                                 {{"object_friction", std::to_string(friction)},
                                  {"judge.hold_time", "1"},
                                  {"judge.disturbance.enabled", "true"}});
  return runHold(s, kRoot);
}

TEST(Disturbance, BreaksAHoldAtLowFrictionAndNotAtHigh) {
  // At 0.02 the brick hangs on (Coulomb: 0.009 suffices for its weight), but with little to
  // spare: a shake or the first newton of pull makes it slip.
  const HoldRecord low = disturbedBrick(0.02);
  ASSERT_TRUE(low.held) << low.detail;
  ASSERT_TRUE(low.disturbance.ran);
  EXPECT_TRUE(!low.disturbance.shake_failed.empty() || low.disturbance.pull_resisted < 1.0)
      << "survived " << low.disturbance.shakes_survived << " shakes and "
      << low.disturbance.pull_resisted << " N";
  // At 1.0 it takes every shake and tens of newtons (about mu times the grip, less its weight).
  const HoldRecord high = disturbedBrick(1.0);
  ASSERT_TRUE(high.held) << high.detail;
  EXPECT_EQ(high.disturbance.shakes_survived, 6) << high.disturbance.shake_failed;
  EXPECT_GT(high.disturbance.pull_resisted, 15.0);
  EXPECT_GT(high.disturbance.pull_resisted, 10 * low.disturbance.pull_resisted);
}

TEST(Disturbance, IsOffUnlessAsked) {
  const HoldScenario s = scenario::loadHoldScenario(
      kRoot + "/experiments/hold/foam_brick_gripper.yaml", kRoot, {{"judge.hold_time", "1"}});
  EXPECT_FALSE(s.judge.disturbance.enabled);
  EXPECT_FALSE(runHold(s, kRoot).disturbance.ran);
}

}  // namespace
}  // namespace orangesim::trial
