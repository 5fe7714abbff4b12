// The robot trial end to end with scripted proposers: a grasp out of reach is infeasible for
// either arm, no grasp is no feasible grasp, and the same seed gives the same trial.
#include "trial/robot_trial.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "proposers/recorded.h"

namespace orangesim::trial {
namespace {

using scene::Effector;
using ::testing::HasSubstr;

std::shared_ptr<const scene::RobotModel> robot() {
  static const auto model = std::make_shared<const scene::RobotModel>(ORANGESIM_SOURCE_DIR);
  return model;
}

RobotTrials trialsWith(proposers::ScriptedProposer::Script script) {
  return RobotTrials(robot(), ORANGESIM_SOURCE_DIR,
                     std::make_unique<proposers::ScriptedProposer>(std::move(script), "scripted"));
}

// A grasp across the middle of the head image, where the head looks: the object's centre.
std::vector<grasp::DecodedGrasp> middleGrasp(const DepthView& view) {
  const cv::Mat& depth = view.depth;
  grasp::DecodedGrasp g;
  g.rect.center = {depth.rows / 2.0, depth.cols / 2.0};
  g.rect.angle = 0;
  g.rect.opening = 60;
  g.rect.jaw = 10;
  g.score = 0.5;
  g.bin = 1;
  return {g};
}

RobotTrialScenario pearOutOfReach() {
  RobotTrialScenario sc;
  sc.object_id = "016_pear";
  sc.object_position = {1.3, 0.0};  // the table's far end
  sc.position_noise = 0.01;
  sc.settle_time = 0.2;
  return sc;
}

TEST(RobotTrial, AGraspOutOfReachIsNoFeasibleGraspForEitherArm) {
  RobotTrials trials = trialsWith(middleGrasp);
  RobotTrialScenario sc = pearOutOfReach();
  // Only the arm under test is checked unless the other arm is asked for too.
  const RobotTrialRecord own = trials.run(sc, 1, 0);
  ASSERT_EQ(own.candidates.size(), 1u);
  EXPECT_EQ(own.candidates.front().arms.size(), 1u);
  EXPECT_EQ(own.candidates.front().arms.count(sc.arm), 1u);
  sc.other_arm = true;
  const RobotTrialRecord r = trials.run(sc, 1, 0);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.reason, "no_feasible_grasp");
  ASSERT_EQ(r.candidates.size(), 1u);
  const BinCandidate& c = r.candidates.front();
  EXPECT_TRUE(c.placed);
  // The grasp lies on the pear: 1.3 m ahead, between the table top and the pear's 10 cm.
  EXPECT_NEAR(c.tcp.translation().x(), 1.3, 0.08);
  EXPECT_GT(c.tcp.translation().z(), 0.72);
  EXPECT_LT(c.tcp.translation().z(), 0.84);
  for (Effector arm : {Effector::kGripper, Effector::kHand}) {
    EXPECT_FALSE(c.arms.at(arm).feasible) << scene::armName(arm);
    EXPECT_THAT(c.arms.at(arm).why_not, HasSubstr("no_ik")) << scene::armName(arm);
  }
  EXPECT_EQ(r.executed_bin, -1);
  EXPECT_NEAR(r.object_position.x(), 1.3, 0.011);
}

TEST(RobotTrial, NoProposedGraspIsNoFeasibleGraspAndTheSameSeedGivesTheSameTrial) {
  RobotTrials none =
      trialsWith([](const DepthView&) { return std::vector<grasp::DecodedGrasp>{}; });
  RobotTrialScenario sc = pearOutOfReach();
  sc.object_position = {0.65, 0.0};
  const RobotTrialRecord a = none.run(sc, 5, 2), b = none.run(sc, 5, 2), c = none.run(sc, 5, 3);
  EXPECT_EQ(a.reason, "no_feasible_grasp");
  EXPECT_THAT(a.detail, HasSubstr("no grasp"));
  EXPECT_TRUE(a.candidates.empty());
  EXPECT_EQ(a.object_position, b.object_position);
  EXPECT_EQ(a.object_yaw, b.object_yaw);
  EXPECT_NE(a.object_yaw, c.object_yaw);  // another trial, another draw
}

}  // namespace
}  // namespace orangesim::trial
