// The hold scenario files: per-link contact overrides reach the world, the physics section reads
// every solver setting, and mistakes are errors naming the key.
#include "scenario/hold_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "testutil/temp_dir.h"

namespace orangesim::scenario {
namespace {

using trial::HoldRecord;
using trial::HoldScenario;
using trial::RobotHoldScenario;
using trial::runHold;

const std::string kRoot = ORANGESIM_SOURCE_DIR;

// The scenario overrides the URDFs' <contact> per link: pads of 0.01 against the can's 0.5
// (Bullet multiplies them) leave μ = 0.005, far below Coulomb's 0.063, and the can slips.
TEST(HoldScenarioFile, PerLinkContactOverridesReachTheWorld) {
  testing::TempDir dir;
  const std::string grasp =
      "object: 001_chips_can\nobject_position: [0.6, 0]\neffector: gripper\n"
      "grasp: {position: [0.6, 0.0, 0.85], approach: [0, 0, -1], axis: [0, 1, 0]}\n"
      "motion: {opening: 0.045}\n";
  testing::writeFile(dir / "slippery.yaml",
                     grasp +
                         "contacts:\n  effector/gripper_left_finger_link: {lateral: 0.01}\n"
                         "  effector/gripper_right_finger_link: {lateral: 0.01, spinning: 0}\n");
  const HoldScenario s = loadHoldScenario(dir / "slippery.yaml", kRoot);
  EXPECT_DOUBLE_EQ(s.contacts.at("effector").at("gripper_left_finger_link").lateral, 0.01);
  EXPECT_DOUBLE_EQ(s.contacts.at("effector").at("gripper_left_finger_link").rolling, -1);
  const HoldRecord r = runHold(s, kRoot);
  EXPECT_FALSE(r.held);
  EXPECT_EQ(r.reason, "slipped") << r.detail;

  testing::writeFile(dir / "typo.yaml",
                     grasp + "contacts:\n  effector/no_such_link: {lateral: 1}\n");
  try {
    runHold(loadHoldScenario(dir / "typo.yaml", kRoot), kRoot);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("no link 'no_such_link'"));
  }
  testing::writeFile(dir / "badbody.yaml", grasp + "contacts:\n  table: {lateral: 1}\n");
  EXPECT_THROW(loadHoldScenario(dir / "badbody.yaml", kRoot), Error);
}

TEST(HoldScenarioFile, ErrorsNameTheKey) {
  testing::TempDir dir;
  testing::writeFile(dir / "bad.yaml",
                     "object: 001_chips_can\nobject_position: [0.6, 0]\neffector: claw\n");
  try {
    loadHoldScenario(dir / "bad.yaml", kRoot);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("bad.yaml:3: key 'effector': unknown end effector "
                                               "'claw'"));
  }
  testing::writeFile(dir / "bad2.yaml",
                     "object: 999_nothing\nobject_position: [0.6, 0]\neffector: gripper\ngrasp: "
                     "{position: [0, 0, 1], "
                     "approach: [0, 0, -1], axis: [0, 1, 0]}\n");
  EXPECT_THROW(loadHoldScenario(dir / "bad2.yaml", kRoot), Error);
  testing::writeFile(dir / "bad3.yaml",
                     "object: 001_chips_can\nobject_position: [0.6, 0]\neffector: gripper\ngrasp: "
                     "{position: [0, 0, 1], "
                     "approach: [0, 0, -1], axis: [0, 0, 1]}\n");
  try {
    loadHoldScenario(dir / "bad3.yaml", kRoot);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("parallel"));
  }
  // Values that would run without end or silently fall back are refused, with their range.
  const std::string hold = kRoot + "/experiments/hold/pear_gripper.yaml";
  auto error = [&](const std::string& set) {
    try {
      loadHoldScenario(hold, kRoot, {parseOverride(set)});
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(error("motion.lift_speed=1e-9"),
              ::testing::HasSubstr("--set 'motion.lift_speed': 1e-09 is outside [0.001, 1] m/s"));
  EXPECT_THAT(error("physics.substeps=100000000"),
              ::testing::HasSubstr("100000000 is outside [1, 100]"));
  EXPECT_THAT(error("object_friction=-7"), ::testing::HasSubstr("-7 is outside [0, 10]"));
  EXPECT_THAT(error("grasp.approach=[0, 0, 0]"),
              ::testing::HasSubstr("--set 'grasp.approach': is zero"));  // not grasp.axis
}

TEST(RobotHoldScenarioFile, ParsesTheShippedScenarioAndNamesBadKeys) {
  const Config shipped = Config::load(kRoot + "/experiments/hold/chips_can_robot.yaml");
  ASSERT_TRUE(isRobotHoldScenario(shipped));
  const RobotHoldScenario s = parseRobotHoldScenario(shipped, kRoot);
  EXPECT_EQ(s.name, "chips_can_robot");
  EXPECT_EQ(s.object_id, "001_chips_can");
  EXPECT_DOUBLE_EQ(s.grasp_height, 0.12);
  EXPECT_DOUBLE_EQ(s.lift, 0.2);
  try {
    parseRobotHoldScenario(
        Config::parse("object: 001_chips_can\neffector: robot_gripper\ngrasp: {}\n", "bad.yaml"),
        kRoot);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("grasp"));
  }
  EXPECT_THROW(
      parseRobotHoldScenario(
          Config::parse("object: 999_nothing\neffector: robot_gripper\n", "bad.yaml"), kRoot),
      Error);
}

// A robot view's joints are the robot URDF's, within their limits: a mistake is the key's error
// as the file is read, not a failure while the world is built.
TEST(RobotViewScenarioFile, JointsAreCheckedAgainstTheRobotAsTheFileIsRead) {
  const std::string path = kRoot + "/experiments/render/chips_can_view.yaml";
  auto error = [&](const std::string& set) {
    try {
      parseRobotViewScenario(Config::load(path).withOverrides({parseOverride(set)}), kRoot);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(error("joints.no_such_joint=1"),
              ::testing::HasSubstr("'joints.no_such_joint': the robot (" + kRoot +
                                   "/robots/tiago_dual/tiago_dual.urdf) has no moving joint"));
  EXPECT_THAT(error("joints.torso_lift_joint=9"),
              ::testing::HasSubstr("'joints.torso_lift_joint': 9 is outside the joint's limits"));
  EXPECT_EQ(error("joints.torso_lift_joint=0.1"), "no error");
  const scene::RobotViewScenario s = parseRobotViewScenario(
      Config::load(path).withOverrides({parseOverride("joints.torso_lift_joint=0.1")}), kRoot);
  EXPECT_EQ(s.joints.at("torso_lift_joint"), 0.1);
  EXPECT_GT(s.joints.size(), 1u);  // the defaults of the other joints stay
}

}  // namespace
}  // namespace orangesim::scenario
