// The robot experiment's summary: successes per object and arm beside the paper's, the outcomes
// per arm, and a CSV row per object and arm with a column per outcome.
#include "experiment/summary.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace orangesim::experiment {
namespace {

using scene::Effector;
using ::testing::HasSubstr;

scenario::TrialResult result(const std::string& object, Effector arm, bool held,
                             const std::string& reason) {
  scenario::TrialResult r;
  r.object = object;
  r.arm = arm;
  r.success = held;
  r.reason = reason;
  r.wall_seconds = 2;
  r.sim_seconds = 20;
  return r;
}

TEST(Summary, TablesCountPerObjectAndArmBesideThePaper) {
  scenario::RobotExperiment e;
  e.name = "tiny";
  e.objects = {"016_pear", "025_mug"};
  e.arms = {Effector::kGripper, Effector::kHand};
  e.scenarios[Effector::kGripper] = trial::RobotTrialScenario{};
  e.paper = {{Effector::kGripper, {4, 3}}, {Effector::kHand, {2, 4}}};
  e.paper_trials = 5;
  RobotRunSummary s;
  s.results = {result("016_pear", Effector::kGripper, true, "held"),
               result("016_pear", Effector::kGripper, false, "slipped"),
               result("025_mug", Effector::kHand, false, "missed")};
  s.jobs = 1;
  const std::string md = summaryMarkdown(e, s);
  EXPECT_THAT(md, HasSubstr("# tiny: grasps held for 10 s"));
  EXPECT_THAT(md, HasSubstr("| 016_pear | 1/2 | 4/5 | 0/0 | 2/5 |"));
  EXPECT_THAT(md, HasSubstr("| **all** | **1/2** | 7/10 | **0/1** | 6/10 |"));
  EXPECT_THAT(md, HasSubstr("| slipped | 1 | 0 |"));
  EXPECT_THAT(md, HasSubstr("| missed | 0 | 1 |"));
  const std::string csv = summaryCsv(e, s);
  EXPECT_THAT(csv,
              HasSubstr("object,arm,effector,trials,successes,paper_successes,paper_trials,held"));
  EXPECT_THAT(csv, HasSubstr("016_pear,left,gripper,2,1,4,5,1,0,0,0,0,1,0,0\n"));
  EXPECT_THAT(csv, HasSubstr("025_mug,right,hand,1,0,4,5,0,0,0,1,0,0,0,0\n"));
}

}  // namespace
}  // namespace orangesim::experiment
