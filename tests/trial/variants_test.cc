// Holds and robot trials on morphology variants and scaled objects: the variant is what the
// physics sees (a gripper whose stroke is narrower than the can cannot take it; a hand with two
// fingers still closes), and a scenario that asks for a variant it was not given is refused.
#include "trial/variants.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "core/error.h"
#include "scenario/hold_file.h"
#include "scene/morphology.h"
#include "sim/hand_controller.h"
#include "sim/world.h"

namespace orangesim::trial {
namespace {

namespace fs = std::filesystem;
const std::string kRoot = ORANGESIM_SOURCE_DIR;

HoldScenario hold(const std::string& name) {
  return scenario::loadHoldScenario(kRoot + "/experiments/hold/" + name + ".yaml", kRoot);
}

std::string variantsDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("orangesim_variants_" + name);
  fs::remove_all(dir);
  return dir.string();
}

TEST(Variants, AStrokeNarrowerThanTheCanCannotTakeIt) {
  HoldScenario s = hold("chips_can_gripper");  // the 75 mm can, fingers open 45 mm each
  EXPECT_TRUE(runHold(s, kRoot).held);
  s.morphology.gripper.stroke = 0.03;      // 60 mm between the pads at most
  EXPECT_THROW(runHold(s, kRoot), Error);  // no variant written: refused, not ignored
  useVariants(s, kRoot, variantsDir("stroke"));
  ASSERT_FALSE(s.effector_variant.empty());
  EXPECT_TRUE(s.object_variant.empty());
  const HoldRecord r = runHold(s, kRoot);
  EXPECT_FALSE(r.held) << r.reason << ": " << r.detail;
}

TEST(Variants, AHandWithTwoFingersHasTwoActuators) {
  HoldScenario s = hold("mug_hand");
  s.morphology.hand.fingers = 2;
  useVariants(s, kRoot, variantsDir("fingers"));
  EXPECT_FALSE(sim::loadUrdf(s.effector_variant).model->getLink("hand_middle_1_link"));
  // The hand on a fixed base closes its two fingers on nothing.
  const std::string path =
      scene::morphologyVariant(kRoot + "/robots/hand/hand.urdf", s.morphology, variantsDir("two"));
  sim::World world;
  sim::Body& hand = world.addBody(sim::loadUrdf(path), Pose::Identity(), true, "hand");
  const auto actuators = sim::UnderactuatedHandController::hey5ActuatorsOf(hand);
  ASSERT_EQ(actuators.size(), 2u);
  EXPECT_EQ(actuators[0].name, "thumb");
  EXPECT_EQ(actuators[1].name, "index");
  sim::UnderactuatedHandController controller(world, hand, actuators);
  controller.close();
  world.stepFor(0.5);
  EXPECT_GT(hand.jointPosition("hand_index_1_joint"), 0.3);
  EXPECT_THROW(sim::UnderactuatedHandController::hey5ActuatorsOf(
                   world.addBody(sim::loadUrdf(kRoot + "/robots/gripper/gripper.urdf"),
                                 Pose::Identity(), true, "gripper")),
               Error);
}

TEST(Variants, AScaledObjectIsHeavierAndItsVariantIsUsed) {
  HoldScenario s = hold("foam_brick_gripper");
  s.object_scale = 1.5;
  EXPECT_THROW(holdScene(s, kRoot), Error);
  useVariants(s, kRoot, variantsDir("object"));
  ASSERT_FALSE(s.object_variant.empty());
  const sim::UrdfFile shipped = sim::loadUrdf(s.object_urdf),
                      scaled = sim::loadUrdf(s.object_variant);
  EXPECT_NEAR(scaled.model->getRoot()->inertial->mass,
              3.375 * shipped.model->getRoot()->inertial->mass, 1e-12);
  EXPECT_EQ(holdScene(s, kRoot).bodies.front().urdf, s.object_variant);
}

TEST(Variants, RobotTrialsTakeTheObjectsVariantsAndTheRobotsMorphology) {
  RobotTrialScenario sc;
  sc.object_scale = 0.8;
  useObjectVariants(sc, {"025_mug", "016_pear"}, kRoot, variantsDir("robot"));
  EXPECT_EQ(sc.object_variants.size(), 2u);
  sc.object_scale = 1.0;
  useObjectVariants(sc, {"025_mug"}, kRoot, variantsDir("robot"));
  EXPECT_TRUE(sc.object_variants.empty());
  scene::Morphology m;
  m.gripper.stroke = 0.04;
  EXPECT_DOUBLE_EQ(robotVariant(m, kRoot, variantsDir("robot"))->gripperStroke(), 0.04);
  EXPECT_DOUBLE_EQ(robotVariant({}, kRoot, variantsDir("robot"))->gripperStroke(), 0.045);
}

}  // namespace
}  // namespace orangesim::trial
