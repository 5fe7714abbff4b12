// Trial records as JSON: a hold's judge record with its units in the keys, a robot trial's line
// of trials.jsonl (every bin's grasp, each arm's feasibility, the hold), and the part a summary
// reads back from it.
#include "scenario/records.h"

#include <gtest/gtest.h>

namespace orangesim::scenario {
namespace {

using scene::Effector;

trial::RobotTrialRecord aTrial() {
  trial::RobotTrialRecord r;
  r.scenario = "ycb";
  r.object = "016_pear";
  r.arm = Effector::kHand;
  r.seed = 7;
  r.trial = 3;
  r.success = true;
  r.reason = "held";
  r.executed_bin = 1;
  r.plan_seconds = 0.25;
  trial::BinCandidate placed;
  placed.bin = 1;
  placed.placed = true;
  placed.tcp = poseAt(0.6, -0.2, 0.8);
  placed.opening = 0.07;
  placed.arms[Effector::kHand] = {true, "", 0.1};
  placed.arms[Effector::kGripper] = {false, "no_ik: out of reach", 0.05};
  trial::BinCandidate not_placed;
  not_placed.bin = 2;
  r.candidates = {placed, not_placed};
  r.hold.held = true;
  r.hold.reason = "held";
  r.hold.grip_force = 12.5;
  return r;
}

TEST(Records, ARobotTrialsLineHoldsItsGraspsAndReadsBack) {
  const nlohmann::json j = toJson(aTrial());
  EXPECT_EQ(j.at("arm"), "right");
  EXPECT_EQ(j.at("effector"), "hand");
  EXPECT_EQ(j.at("executed_bin"), 1);
  EXPECT_DOUBLE_EQ(j.at("grip_force_n").get<double>(), 12.5);
  const nlohmann::json& c = j.at("candidates");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].at("grasp_m"), (std::vector<double>{0.6, -0.2, 0.8}));
  EXPECT_EQ(c[0].at("arms").at("left").at("why_not"), "no_ik: out of reach");
  EXPECT_TRUE(c[0].at("arms").at("right").at("feasible").get<bool>());
  EXPECT_FALSE(c[1].contains("grasp_m"));  // not placed: no pose
  EXPECT_TRUE(j.at("hold").at("held").get<bool>());

  const TrialResult t = trialResultFromJson(nlohmann::json::parse(j.dump()));
  EXPECT_EQ(t.object, "016_pear");
  EXPECT_EQ(t.arm, Effector::kHand);
  EXPECT_EQ(t.trial, 3);
  EXPECT_EQ(t.seed, 7u);
  EXPECT_TRUE(t.success);
  EXPECT_DOUBLE_EQ(t.plan_seconds, 0.25);
}

TEST(Records, AHoldRecordNamesItsUnits) {
  trial::HoldRecord r;
  r.reason = "slipped";
  r.slip = 0.012;
  const nlohmann::json j = toJson(r);
  EXPECT_EQ(j.at("reason"), "slipped");
  EXPECT_DOUBLE_EQ(j.at("slip_m").get<double>(), 0.012);
  for (const char* key : {"held_for_s", "grip_force_n", "lift_height_m", "sim_time_s"})
    EXPECT_TRUE(j.contains(key)) << key;
}

TEST(Records, ALineThatIsNotATrialIsAnError) {
  EXPECT_ANY_THROW(trialResultFromJson(nlohmann::json::parse("{\"object\": \"pear\"}")));
  EXPECT_ANY_THROW(trialResultFromJson(nlohmann::json::parse(
      "{\"object\": \"pear\", \"arm\": \"middle\", \"trial\": 0, \"seed\": 1, \"success\": "
      "false, \"reason\": \"missed\", \"times_s\": {}}")));
}

}  // namespace
}  // namespace orangesim::scenario
