// The robot experiment's file: the shipped one reads as the paper's experiment, mistakes are
// errors naming the key, the object may stand towards the arm under test, and each arm may
// approach its own way.
#include "scenario/experiment_file.h"

#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "testutil/temp_dir.h"

namespace orangesim::scenario {
namespace {

using scene::Effector;
using ::testing::HasSubstr;
using trial::ApproachAxis;

const std::string kRoot = ORANGESIM_SOURCE_DIR;

TEST(ExperimentFile, TheExperimentFileReadsAsThePapersExperiment) {
  const RobotExperiment e = loadRobotExperiment(
      std::string(ORANGESIM_SOURCE_DIR) + "/experiments/ycb_per_arm.yaml", ORANGESIM_SOURCE_DIR);
  EXPECT_EQ(e.objects.size(), 5u);
  EXPECT_EQ(e.arms, (std::vector<Effector>{Effector::kGripper, Effector::kHand}));
  EXPECT_EQ(e.trials, 5);
  int left = 0, right = 0;
  for (int v : e.paper.at(Effector::kGripper)) left += v;
  for (int v : e.paper.at(Effector::kHand)) right += v;
  EXPECT_EQ(left, 21);
  EXPECT_EQ(right, 15);
  // The hand's light phalanges step at 1 kHz; the gripper at 240 Hz.
  EXPECT_NEAR(e.scenarios.at(Effector::kHand).physics.time_step, 1e-3, 1e-12);
  EXPECT_NEAR(e.scenarios.at(Effector::kGripper).physics.time_step, 1.0 / 240, 1e-12);
  // Both at most 25 solver iterations a step (docs/RESULTS.md, session 7), the rest PHYSICS.md's.
  for (const auto& [arm, s] : e.scenarios) {
    EXPECT_EQ(s.physics.solver_iterations, 25);
    EXPECT_EQ(s.physics.solver_residual, sim::WorldSettings{}.solver_residual);
    EXPECT_FALSE(s.check_all);
  }
  // The hand's rows keep their responses for 1 mrad, the gripper's for PHYSICS.md's 0.01.
  EXPECT_DOUBLE_EQ(e.scenarios.at(Effector::kHand).physics.response_reuse_tolerance, 1e-3);
  EXPECT_DOUBLE_EQ(e.scenarios.at(Effector::kGripper).physics.response_reuse_tolerance,
                   sim::WorldSettings{}.response_reuse_tolerance);
  EXPECT_TRUE(e.scenarios.at(Effector::kGripper).random_yaw);
}

TEST(ExperimentFile, BadExperimentFilesNameTheirMistake) {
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
  EXPECT_THAT([&] { load("objects: [016_pear]\nproposals: {per_bin: 0}\n"); },
              ::testing::ThrowsMessage<Error>(HasSubstr("proposals.per_bin")));
  EXPECT_THAT([&] { load("objects: [016_pear]\nproposals: {peaks: 3}\n"); },
              ::testing::ThrowsMessage<Error>(HasSubstr("peaks")));
  EXPECT_THAT([&] { load("objects: [016_pear]\nproposals: {border: -1}\n"); },
              ::testing::ThrowsMessage<Error>(HasSubstr("proposals.border")));
  const RobotExperiment e =
      load("objects: [016_pear]\nproposals: {per_bin: 4, min_distance: 6, border: 3}\n");
  EXPECT_EQ(e.proposals.per_bin, 4);
  EXPECT_EQ(e.proposals.distance, 6);
  EXPECT_EQ(e.proposals.border, 3);
  EXPECT_EQ(load("objects: [016_pear]\n").proposals.per_bin, 1);  // the paper's one grasp a bin
  EXPECT_FALSE(load("objects: [016_pear]\n").scenarios.at(Effector::kHand).other_arm);
  EXPECT_TRUE(load("objects: [016_pear]\nplanning: {other_arm: true}\n")
                  .scenarios.at(Effector::kGripper)
                  .other_arm);
  // The head camera's sensor model is on unless turned off; its numbers are checked.
  const auto noise = load("objects: [016_pear]\n").scenarios.at(Effector::kGripper).camera_noise;
  ASSERT_TRUE(noise.has_value());
  EXPECT_DOUBLE_EQ(noise->baseline, render::DepthNoise{}.baseline);
  EXPECT_FALSE(load("objects: [016_pear]\ncamera: {noise: false}\n")
                   .scenarios.at(Effector::kHand)
                   .camera_noise.has_value());
  EXPECT_DOUBLE_EQ(load("objects: [016_pear]\ncamera: {disparity_sigma: 0.2}\n")
                       .scenarios.at(Effector::kHand)
                       .camera_noise->disparity_sigma,
                   0.2);
  EXPECT_THAT([&] { load("objects: [016_pear]\ncamera: {baseline: -1}\n"); },
              ::testing::ThrowsMessage<Error>(HasSubstr("camera")));
  EXPECT_THAT([&] { load("objects: [016_pear]\ncamera: {noice: true}\n"); },
              ::testing::ThrowsMessage<Error>(HasSubstr("noice")));
  const RobotExperiment low =
      load("objects: [016_pear]\ngrasp: {right: {side_height: 0, side_centring: true}}\n");
  EXPECT_DOUBLE_EQ(low.scenarios.at(Effector::kHand).grasp.at(Effector::kHand).aim.side_height, 0);
  EXPECT_TRUE(low.scenarios.at(Effector::kHand).grasp.at(Effector::kHand).aim.side_centring);
  EXPECT_DOUBLE_EQ(load("objects: [016_pear]\ngrasp: {left: {min_centre_height: 0.01}}\n")
                       .scenarios.at(Effector::kGripper)
                       .grasp.at(Effector::kGripper)
                       .min_centre_height,
                   0.01);
  EXPECT_THAT([&] { load("objects: [016_pear]\ngrasp: {left: {min_centre_height: -1}}\n"); },
              ::testing::ThrowsMessage<Error>(HasSubstr("min_centre_height")));
  EXPECT_THAT([&] { load("objects: [016_pear]\ngrasp: {right: {side_height: 2}}\n"); },
              ::testing::ThrowsMessage<Error>(HasSubstr("side_height")));
  EXPECT_THAT([&] { load("objects: [016_pear]\nplanning: {other_arm: 3}\n"); },
              ::testing::ThrowsMessage<Error>(HasSubstr("other_arm")));
}

// Values that YAML accepts but the experiment cannot mean are refused when the file is read,
// naming file, line, key, value and range: repeated arms or objects, no arm, a negative seed or
// friction, an unknown planner, and settings that would run without end.
TEST(ExperimentFile, ValuesOutOfTheirRangeAreRefusedAtLoadTime) {
  testing::TempDir dir;
  auto error = [&](const std::string& text) {
    const std::string path = dir / "e.yaml";
    std::ofstream(path) << "objects: [016_pear]\n" << text << "\n";
    try {
      loadRobotExperiment(path, ORANGESIM_SOURCE_DIR);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string at = dir / "e.yaml:2: key ";
  EXPECT_THAT(error("arms: [left, left]"), HasSubstr(at + "'arms': the left arm is there twice"));
  EXPECT_THAT(error("arms: []"), HasSubstr("'arms': needs at least one arm"));
  EXPECT_THAT(error("seed: -3"), HasSubstr("'seed': must be a whole number from 0 to"));
  std::ofstream(dir / "s.yaml") << "objects: [016_pear, 025_mug]\nseed: 4611686018427387903\n";
  // Read from its digits, not rounded through a double.
  EXPECT_EQ(loadRobotExperiment(dir / "s.yaml", ORANGESIM_SOURCE_DIR).seed, 4611686018427387903ull);
  std::ofstream(dir / "s.yaml") << "objects: [016_pear, 016_pear]\n";
  EXPECT_THAT([&] { loadRobotExperiment(dir / "s.yaml", ORANGESIM_SOURCE_DIR); },
              ::testing::ThrowsMessage<Error>(HasSubstr("'016_pear' is there twice")));
  EXPECT_THAT(error("object_friction: -7"),
              HasSubstr(at + "'object_friction': -7 is outside [0, 10]"));
  EXPECT_THAT(error("planning: {planner: rrtstar}"), HasSubstr("unknown planner 'rrtstar'"));
  EXPECT_THAT(error("trials: 100000000"), HasSubstr("100000000 is outside [1, 100000]"));
  EXPECT_THAT(error("motion: {lift_speed: 1.0e-9}"),
              HasSubstr("'motion.lift_speed': 1e-09 is outside [0.001, 1] m/s"));
  EXPECT_THAT(error("physics: {substeps: 100000000}"),
              HasSubstr("'physics.substeps': 100000000 is outside [1, 100]"));
}

// physics for both arms, then under an arm's name its own; the hand's step stays 1 ms unless
// given.
TEST(ExperimentFile, EachArmMayHaveItsOwnPhysics) {
  testing::TempDir dir;
  auto load = [&](const std::string& text) {
    const std::string path = dir / "e.yaml";
    std::ofstream(path) << "objects: [016_pear]\n" << text;
    return loadRobotExperiment(path, ORANGESIM_SOURCE_DIR);
  };
  const RobotExperiment e = load(
      "physics: {solver_iterations: 20, left: {solver_iterations: 30}, right: "
      "{response_reuse_tolerance: 0.002}}\nplanning: {check_all: true}\n");
  const sim::WorldSettings& left = e.scenarios.at(Effector::kGripper).physics;
  const sim::WorldSettings& right = e.scenarios.at(Effector::kHand).physics;
  EXPECT_EQ(left.solver_iterations, 30);
  EXPECT_EQ(right.solver_iterations, 20);
  EXPECT_DOUBLE_EQ(right.response_reuse_tolerance, 0.002);
  EXPECT_DOUBLE_EQ(left.response_reuse_tolerance, sim::WorldSettings{}.response_reuse_tolerance);
  EXPECT_NEAR(right.time_step, 1e-3, 1e-12);
  EXPECT_TRUE(e.scenarios.at(Effector::kHand).check_all);
  EXPECT_THAT([&] { load("physics: {right: {solver_iteration: 3}}\n"); },
              ::testing::ThrowsMessage<Error>(HasSubstr("physics.right.solver_iteration")));
  EXPECT_THAT([&] { load("physics: {middle: {solver_iterations: 3}}\n"); },
              ::testing::ThrowsMessage<Error>(HasSubstr("middle")));
  EXPECT_THAT([&] { load("physics: {left: {solver_iterations: 0}}\n"); },
              ::testing::ThrowsMessage<Error>(HasSubstr("physics.left.solver_iterations")));
}

// toward_arm puts the object on the executing arm's side: +y for the left arm, -y for the right.
TEST(ExperimentFile, TheObjectMayStandTowardsTheArmUnderTest) {
  testing::TempDir dir;
  const std::string path = dir / "e.yaml";
  std::ofstream(path)
      << "objects: [016_pear]\nplacement: {position: [0.7, 0.05], toward_arm: 0.2}\n";
  const RobotExperiment e = loadRobotExperiment(path, ORANGESIM_SOURCE_DIR);
  EXPECT_TRUE(
      e.scenarios.at(Effector::kGripper).object_position.isApprox(Eigen::Vector2d(0.7, 0.25)));
  EXPECT_TRUE(
      e.scenarios.at(Effector::kHand).object_position.isApprox(Eigen::Vector2d(0.7, -0.15)));
}

// The approach for both arms, and an arm's own where its grasp section names one.
TEST(ExperimentFile, EachArmMayApproachItsOwnWay) {
  testing::TempDir dir;
  const std::string path = dir / "e.yaml";
  std::ofstream(path) << "objects: [016_pear]\napproach: {along: axis}\n"
                         "grasp: {right: {approach: normal, palm_shift: 0.02, thumb_shift: 0.01, "
                         "low_from_above: true}}\n";
  const RobotExperiment e = loadRobotExperiment(path, ORANGESIM_SOURCE_DIR);
  for (Effector arm : {Effector::kGripper, Effector::kHand}) {
    const auto& grasp = e.scenarios.at(arm).grasp;
    EXPECT_EQ(grasp.at(Effector::kGripper).aim.approach, ApproachAxis::kOpticalAxis);
    EXPECT_EQ(grasp.at(Effector::kHand).aim.approach, ApproachAxis::kSurfaceNormal);
    EXPECT_DOUBLE_EQ(grasp.at(Effector::kHand).palm_shift, 0.02);
    EXPECT_DOUBLE_EQ(grasp.at(Effector::kHand).thumb_shift, 0.01);
    EXPECT_TRUE(grasp.at(Effector::kHand).aim.low_from_above);
    EXPECT_FALSE(grasp.at(Effector::kGripper).aim.low_from_above);
  }
  // The YCB experiment's hand wraps from the side and takes low objects from above, the grasp
  // point towards its thumb; the gripper closes level; its model is the one trained on
  // robot-like views with tables.
  const RobotExperiment ycb = loadRobotExperiment(
      std::string(ORANGESIM_SOURCE_DIR) + "/experiments/ycb_per_arm.yaml", ORANGESIM_SOURCE_DIR);
  EXPECT_EQ(ycb.scenarios.at(Effector::kHand).grasp.at(Effector::kHand).aim.approach,
            ApproachAxis::kSide);
  const trial::ArmGraspSettings& ycb_hand =
      ycb.scenarios.at(Effector::kHand).grasp.at(Effector::kHand);
  EXPECT_TRUE(ycb_hand.aim.low_from_above);
  EXPECT_TRUE(ycb_hand.aim.side_centring);
  EXPECT_GT(ycb_hand.thumb_shift, 0.0);
  EXPECT_EQ(ycb.scenarios.at(Effector::kGripper).grasp.at(Effector::kGripper).aim.approach,
            ApproachAxis::kLevel);
  EXPECT_EQ(std::filesystem::path(ycb.model).lexically_normal(),
            std::filesystem::path(ORANGESIM_SOURCE_DIR) / "models/robot_table");
}

}  // namespace
}  // namespace orangesim::scenario
