#include "experiment/robot_trial.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "experiment/robot_experiment.h"
#include "experiment/scenario_io.h"
#include "render/camera.h"
#include "sim/urdf_loader.h"
#include "testutil/temp_dir.h"

namespace orangesim::experiment {
namespace {

using ::testing::HasSubstr;

TEST(RobotTrial, TheHeadLooksAtItsTarget) {
  const sim::UrdfFile robot =
      sim::loadUrdf(std::string(ORANGESIM_SOURCE_DIR) + "/robots/tiago_dual/tiago_dual.urdf");
  const plan::KinematicChain head =
      plan::KinematicChain::fromUrdf(robot, "base_footprint", "head_camera_optical_frame");
  for (const Eigen::Vector3d& target :
       {Eigen::Vector3d(0.6, 0.0, 0.8), Eigen::Vector3d(0.7, 0.2, 0.75),
        Eigen::Vector3d(0.5, -0.15, 0.9)}) {
    const auto [pan, tilt] = headAt(robot, 0.35, target);
    plan::JointVector q(3);
    q << 0.35, pan, tilt;
    const render::Camera camera(render::astraIntrinsics(), head.forward(q));
    const Eigen::Vector3d uv = camera.project(target);
    EXPECT_NEAR(uv.x(), camera.intrinsics().cx, 0.5) << target.transpose();
    EXPECT_NEAR(uv.y(), camera.intrinsics().cy, 0.5) << target.transpose();
    EXPECT_GT(uv.z(), 0);
  }
}

TEST(RobotTrial, TheExperimentFileReadsAsThePapersExperiment) {
  const RobotExperiment e = loadRobotExperiment(
      std::string(ORANGESIM_SOURCE_DIR) + "/experiments/ycb_per_arm.yaml", ORANGESIM_SOURCE_DIR);
  EXPECT_EQ(e.objects.size(), 5u);
  EXPECT_EQ(e.arms, (std::vector<Arm>{Arm::kLeft, Arm::kRight}));
  EXPECT_EQ(e.trials, 5);
  int left = 0, right = 0;
  for (int v : e.paper.at(Arm::kLeft)) left += v;
  for (int v : e.paper.at(Arm::kRight)) right += v;
  EXPECT_EQ(left, 21);
  EXPECT_EQ(right, 15);
  // The hand's light phalanges step at 1 kHz; the gripper at 240 Hz.
  EXPECT_NEAR(e.scenarios.at(Arm::kRight).physics.time_step, 1e-3, 1e-12);
  EXPECT_NEAR(e.scenarios.at(Arm::kLeft).physics.time_step, 1.0 / 240, 1e-12);
  EXPECT_TRUE(e.scenarios.at(Arm::kLeft).random_yaw);
}

TEST(RobotTrial, BadExperimentFilesNameTheirMistake) {
  testing::TempDir dir;
  auto load = [&](const std::string& text) {
    const std::string path = dir / "e.yaml";
    std::ofstream(path) << text;
    return loadRobotExperiment(path, ORANGESIM_SOURCE_DIR);
  };
  EXPECT_THAT([&] { load("objects: [016_pear]\ntrails: 3\n"); },
              ::testing::ThrowsMessage<Error>(HasSubstr("trails")));
  EXPECT_THAT([&] { load("objects: [016_pear]\narms: [middle]\n"); },
              ::testing::ThrowsMessage<Error>(HasSubstr("middle")));
  EXPECT_THAT([&] { load("objects: [999_nothing]\n"); },
              ::testing::ThrowsMessage<Error>(HasSubstr("999_nothing")));
  EXPECT_THAT([&] { load("objects: [016_pear]\npaper: {trials: 5, left: [1, 2]}\n"); },
              ::testing::ThrowsMessage<Error>(HasSubstr("paper.left")));
  EXPECT_THAT([&] { load("objects: [016_pear]\napproach: {along: sideways}\n"); },
              ::testing::ThrowsMessage<Error>(HasSubstr("approach.along")));
  EXPECT_THAT([&] { load("objects: [016_pear]\nplacement: {toward_arm: 0.5}\n"); },
              ::testing::ThrowsMessage<Error>(HasSubstr("placement.toward_arm")));
  EXPECT_THAT([&] { load("objects: [016_pear]\ngrasp: {right: {low_pitch: 2}}\n"); },
              ::testing::ThrowsMessage<Error>(HasSubstr("grasp.right.low_pitch")));
}

// toward_arm puts the object on the executing arm's side: +y for the left arm, -y for the right.
TEST(RobotTrial, TheObjectMayStandTowardsTheArmUnderTest) {
  testing::TempDir dir;
  const std::string path = dir / "e.yaml";
  std::ofstream(path)
      << "objects: [016_pear]\nplacement: {position: [0.7, 0.05], toward_arm: 0.2}\n";
  const RobotExperiment e = loadRobotExperiment(path, ORANGESIM_SOURCE_DIR);
  EXPECT_TRUE(e.scenarios.at(Arm::kLeft).object_position.isApprox(Eigen::Vector2d(0.7, 0.25)));
  EXPECT_TRUE(e.scenarios.at(Arm::kRight).object_position.isApprox(Eigen::Vector2d(0.7, -0.15)));
}

// The approach for both arms, and an arm's own where its grasp section names one.
TEST(RobotTrial, EachArmMayApproachItsOwnWay) {
  testing::TempDir dir;
  const std::string path = dir / "e.yaml";
  std::ofstream(path) << "objects: [016_pear]\napproach: {along: axis}\n"
                         "grasp: {right: {approach: normal, palm_shift: 0.02}}\n";
  const RobotExperiment e = loadRobotExperiment(path, ORANGESIM_SOURCE_DIR);
  for (Arm arm : {Arm::kLeft, Arm::kRight}) {
    const auto& grasp = e.scenarios.at(arm).grasp;
    EXPECT_EQ(grasp.at(Arm::kLeft).aim.approach, ApproachAxis::kOpticalAxis);
    EXPECT_EQ(grasp.at(Arm::kRight).aim.approach, ApproachAxis::kSurfaceNormal);
    EXPECT_DOUBLE_EQ(grasp.at(Arm::kRight).palm_shift, 0.02);
  }
  // The YCB experiment's hand wraps from the side, the gripper along the ray.
  const RobotExperiment ycb = loadRobotExperiment(
      std::string(ORANGESIM_SOURCE_DIR) + "/experiments/ycb_per_arm.yaml", ORANGESIM_SOURCE_DIR);
  EXPECT_EQ(ycb.scenarios.at(Arm::kRight).grasp.at(Arm::kRight).aim.approach, ApproachAxis::kSide);
  EXPECT_GT(ycb.scenarios.at(Arm::kRight).grasp.at(Arm::kRight).aim.low_pitch, 0.0);
  EXPECT_EQ(ycb.scenarios.at(Arm::kLeft).grasp.at(Arm::kLeft).aim.approach, ApproachAxis::kRay);
}

// A grasp across the middle of the head image, where the head looks: the object's centre.
std::vector<grasp::DecodedGrasp> middleGrasp(const cv::Mat& depth) {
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
  RobotTrials trials(ORANGESIM_SOURCE_DIR, middleGrasp);
  const RobotTrialRecord r = trials.run(pearOutOfReach(), 1, 0);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.reason, "no_feasible_grasp");
  ASSERT_EQ(r.candidates.size(), 1u);
  const BinCandidate& c = r.candidates.front();
  EXPECT_TRUE(c.placed);
  // The grasp lies on the pear: 1.3 m ahead, between the table top and the pear's 10 cm.
  EXPECT_NEAR(c.tcp.translation().x(), 1.3, 0.08);
  EXPECT_GT(c.tcp.translation().z(), 0.72);
  EXPECT_LT(c.tcp.translation().z(), 0.84);
  for (Arm arm : {Arm::kLeft, Arm::kRight}) {
    EXPECT_FALSE(c.arms.at(arm).feasible) << toString(arm);
    EXPECT_THAT(c.arms.at(arm).why_not, HasSubstr("no_ik")) << toString(arm);
  }
  EXPECT_EQ(r.executed_bin, -1);
  EXPECT_NEAR(r.object_position.x(), 1.3, 0.011);
}

TEST(RobotTrial, NoProposedGraspIsNoFeasibleGraspAndTheSameSeedGivesTheSameTrial) {
  RobotTrials none(ORANGESIM_SOURCE_DIR,
                   [](const cv::Mat&) { return std::vector<grasp::DecodedGrasp>{}; });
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
}  // namespace orangesim::experiment
