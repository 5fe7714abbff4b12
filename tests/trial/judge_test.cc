// The hold judge: an object kept up and touched for the hold time is held; one that falls is
// dropped; one already down after the lift slipped; a blow-up is its own record.
#include "trial/judge.h"

#include <cmath>

#include <gtest/gtest.h>

#include "sim/scene.h"

namespace orangesim::trial {
namespace {

const std::string kCan =
    std::string(ORANGESIM_SOURCE_DIR) + "/objects/001_chips_can/001_chips_can.urdf";

// A can on a shelf (the judge's "effector") 0.3 m above the table top at z = 0; without the
// shelf it stands on the table.
std::unique_ptr<sim::World> canOn(bool shelf) {
  sim::SceneDescription d;
  d.boxes.push_back(sim::sceneBox("table", {2, 2, 0.1}, poseAt(0, 0, -0.05)));
  if (shelf) d.boxes.push_back(sim::sceneBox("shelf", {0.3, 0.3, 0.02}, poseAt(0, 0, 0.29)));
  d.bodies.push_back(sim::sceneBody("object", kCan, poseAt(0, 0, shelf ? 0.301 : 0.001)));
  auto world = sim::SceneModel(d).build();
  world->stepFor(0.2);
  return world;
}

JudgeSettings shortHold() {
  JudgeSettings s;
  s.hold_time = 1.0;
  return s;
}

TEST(Judge, KeptUpAndTouchedForTheHoldTimeIsHeld) {
  const auto world = canOn(true);
  HoldJudge judge(shortHold(), 0.0, "object", "shelf");
  const HoldRecord r = watchHold(
      judge, *world, world->body("object"), [] { return Pose::Identity(); }, [] { return 3.0; });
  EXPECT_TRUE(r.held) << r.detail;
  EXPECT_EQ(r.reason, "held");
  EXPECT_NEAR(r.held_for, 1.0, 0.01);
  EXPECT_NEAR(r.lift_height, 0.3, 0.005);
  EXPECT_GT(r.mean_contacts, 0);
  EXPECT_NEAR(r.grip_force, 0.205 * 9.81, 0.3);  // the shelf carries the can's weight
  EXPECT_DOUBLE_EQ(r.commanded_force, 3.0);
}

TEST(Judge, ALostContactIsADrop) {
  const auto world = canOn(true);
  HoldJudge judge(shortHold(), 0.0, "object", "no_such_effector");  // never touches
  const HoldRecord r = watchHold(
      judge, *world, world->body("object"), [] { return Pose::Identity(); }, [] { return 0.0; });
  EXPECT_FALSE(r.held);
  EXPECT_EQ(r.reason, "dropped");
  EXPECT_NEAR(r.held_for, shortHold().contact_grace, 0.02);
}

TEST(Judge, AnObjectStillDownAfterTheLiftSlipped) {
  const auto world = canOn(false);
  HoldJudge judge(shortHold(), 0.0, "object", "table");
  const double before = world->time();
  const HoldRecord r = watchHold(
      judge, *world, world->body("object"), [] { return Pose::Identity(); }, [] { return 0.0; });
  EXPECT_EQ(r.reason, "slipped");
  EXPECT_EQ(world->time(), before);  // judged at once, no hold run
}

TEST(Judge, ABlowUpIsASimErrorRecordAndStampsTime) {
  HoldRecord r = simulationErrorRecord(sim::SimulationError("the can flew off"));
  EXPECT_EQ(r.reason, "sim error");
  EXPECT_EQ(r.detail, "the can flew off");
  const auto world = canOn(false);
  stampRecord(r, *world, std::chrono::steady_clock::now());
  EXPECT_NEAR(r.sim_time, world->time(), 1e-12);
  EXPECT_GE(r.wall_time, 0.0);
}

}  // namespace
}  // namespace orangesim::trial
