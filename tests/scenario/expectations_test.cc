// The expect: block: read with its keys checked, and judged against trial records.
#include "scenario/expectations.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "testutil/error_of.h"

namespace orangesim::scenario {
namespace {

using nlohmann::json;
using orangesim::testing::errorOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

Expectations read(const std::string& yaml) {
  return readExpectations(Config::parse(yaml, "e.yaml").section("expect"));
}

// Two gripper trials (one held) and one hand trial (no feasible grasp) of the pear.
std::vector<json> threeTrials() {
  return {json{{"arm", "left"},
               {"object", "016_pear"},
               {"reason", "held"},
               {"hold", {{"slip_m", 0.001}}}},
          json{{"arm", "left"},
               {"object", "016_pear"},
               {"reason", "dropped"},
               {"hold", {{"slip_m", 0.004}}}},
          json{{"arm", "right"}, {"object", "016_pear"}, {"reason", "no_feasible_grasp"}}};
}

TEST(Expectations, EachKindIsJudgedAgainstTheRecords) {
  const Expectations e = read(
      "expect:\n"
      "  held: [{arm: left, min: 1}, {arm: right, min: 1}, {min_rate: 0.3}]\n"
      "  never: [sim_error, dropped]\n"
      "  always: [held, dropped, no_feasible_grasp]\n"
      "  figures: {hold.slip_m: {max: 0.003}, hold.nothing: {min: 0}}\n"
      "  wall_time: {max: 60}\n");
  const Verdict v = judgeExpectations(e, threeTrials(), 75.0);
  EXPECT_FALSE(v.ok());
  EXPECT_THAT(v.passed,
              ElementsAre("held >= 1 (left): 1 of 2", "held rate >= 0.3 (all arms): 1 of 3",
                          "never sim_error: 0 of 3 trials",
                          "always held or dropped or no_feasible_grasp: 3 of 3 trials"));
  EXPECT_THAT(v.failed, ElementsAre("held >= 1 (right): 0 of 1", "never dropped: 1 of 3 trials",
                                    "hold.slip_m in [-inf, 0.003]: 1 of 2 outside",
                                    "hold.nothing in [0, inf]: no trial records hold.nothing",
                                    "wall time <= 60 s: 75.0 s"));
}

// A hold scenario's record names its effector and the judge's "sim error" with a space.
TEST(Expectations, HoldRecordsCountByEffectorAndOutcome) {
  const Expectations e = read("expect: {held: [{arm: gripper, min: 1}], never: [sim_error]}\n");
  EXPECT_TRUE(
      judgeExpectations(e, {json{{"effector", "gripper"}, {"held", true}, {"reason", "held"}}}, 1.0)
          .ok());
  EXPECT_FALSE(
      judgeExpectations(
          e, {json{{"effector", "gripper"}, {"held", false}, {"reason", "sim error"}}}, 1.0)
          .ok());
}

TEST(Expectations, MistakesAreErrorsNamingTheKey) {
  EXPECT_THAT(errorOf([] { read("expect: {never: [sim_eror]}\n"); }),
              HasSubstr("'expect.never': 'sim_eror' is not a trial outcome"));
  EXPECT_THAT(errorOf([] { read("expect: {hold: [{min: 1}]}\n"); }),
              HasSubstr("unknown key 'expect.hold'"));
  EXPECT_THAT(errorOf([] { read("expect: {held: [{arm: left}]}\n"); }),
              HasSubstr("needs one of min and min_rate"));
  EXPECT_THAT(errorOf([] { read("expect: {held: [{min_rate: 2}]}\n"); }),
              HasSubstr("must be in [0, 1]"));
  EXPECT_THAT(errorOf([] { read("expect: {figures: {hold.slip_m: {}}}\n"); }),
              HasSubstr("give min, max or both"));
  EXPECT_TRUE(read("expect: {}\n").empty());
}

}  // namespace
}  // namespace orangesim::scenario
