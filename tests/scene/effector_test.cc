// The end effectors by name and the facts about them: names both ways, tool frames and approach
// axes, and which links count as the effector touching.
#include "scene/effector.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "testutil/error_of.h"

namespace orangesim::scene {
namespace {

TEST(Effector, NamesBothWays) {
  for (Effector e : {Effector::kGripper, Effector::kHand}) {
    EXPECT_EQ(parseEffector(toString(e)), e);
    EXPECT_EQ(parseArm(armName(e)), e);
    EXPECT_EQ(parseArm(toString(e)), e);
  }
  EXPECT_STREQ(armName(Effector::kGripper), "left");
  EXPECT_STREQ(armName(Effector::kHand), "right");
  EXPECT_THAT(testing::errorOf([] { parseEffector("left"); }), ::testing::HasSubstr("'left'"));
  EXPECT_THAT(testing::errorOf([] { parseArm("middle"); }), ::testing::HasSubstr("'middle'"));
}

TEST(Effector, ToolFramesAxesAndLinks) {
  EXPECT_STREQ(tcpLink(Effector::kGripper), "gripper_grasping_frame");
  EXPECT_STREQ(tcpLink(Effector::kHand), "hand_grasping_frame");
  EXPECT_EQ(approachAxis(Effector::kGripper), Eigen::Vector3d::UnitX());
  EXPECT_EQ(approachAxis(Effector::kHand), Eigen::Vector3d::UnitY());
  EXPECT_TRUE(isEffectorLink(Effector::kGripper, "gripper_left_finger_link"));
  EXPECT_FALSE(isEffectorLink(Effector::kGripper, "gripper_link"));  // the body, not a finger
  EXPECT_TRUE(isEffectorLink(Effector::kHand, "hand_link"));         // the palm
  EXPECT_TRUE(isEffectorLink(Effector::kHand, "hand_index_2_link"));
  EXPECT_FALSE(isEffectorLink(Effector::kHand, "arm_right_7_link"));
  EXPECT_DOUBLE_EQ(kGripperStroke, 0.045);
}

}  // namespace
}  // namespace orangesim::scene
