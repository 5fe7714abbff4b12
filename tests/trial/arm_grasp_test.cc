// How each arm places an image grasp: its defaults (ROBOT.md's pre-grasp distances), the hand's
// frame from the gripper's convention, the flipped grasp, and placement with its reasons.
#include "trial/arm_grasp.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/units.h"

namespace orangesim::trial {
namespace {

using scene::Effector;

// Seen straight down from 1 m above the floor: a block 10 cm tall and about 4.6 cm (20 px) wide
// in the middle, the floor (z = 0) around it.
struct TopView {
  render::Camera camera{render::CameraIntrinsics::fromFieldOfView(200, 200, 0.5, 0.1, 5.0),
                        render::lookAt({0, 0, 1}, {0, 0, 0})};
  cv::Mat depth = cv::Mat(200, 200, CV_32F, cv::Scalar(1.0f));
  TopView() { depth(cv::Rect(90, 90, 20, 20)).setTo(0.9f); }
};

grasp::GraspRect acrossTheBlock() {
  grasp::GraspRect r;
  r.center = {99.5, 99.5};
  r.angle = 0;
  r.opening = 30;  // px, beyond the block's 20
  r.jaw = 10;
  return r;
}

TEST(ArmGrasp, DefaultsAreRobotMdsPerArm) {
  const ArmGraspSettings g = defaultGraspSettings(Effector::kGripper);
  const ArmGraspSettings h = defaultGraspSettings(Effector::kHand);
  EXPECT_DOUBLE_EQ(g.pregrasp, 0.20);
  EXPECT_DOUBLE_EQ(h.pregrasp, 0.10);
  EXPECT_DOUBLE_EQ(g.palm_shift, 0.0);
  EXPECT_GT(h.palm_shift, 0.0);
  EXPECT_GT(h.placement.max_opening, g.placement.max_opening);  // the hand opens wider
  EXPECT_EQ(g.aim.approach, ApproachAxis::kRay);
}

TEST(ArmGrasp, TheHandsFrameSwapsApproachAndClosingAndStaysRightHanded) {
  Pose g = poseAt(0.5, 0.1, 0.8);
  g.rotate(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 1, 0).normalized()));
  EXPECT_TRUE(effectorPose(Effector::kGripper, g, 0.02).isApprox(g));
  const Pose h = effectorPose(Effector::kHand, g, 0.02);
  EXPECT_TRUE(h.rotation().col(0).isApprox(g.rotation().col(1)));  // squeezes along the closing
  EXPECT_TRUE(h.rotation().col(1).isApprox(g.rotation().col(0)));  // approaches out of the palm
  EXPECT_NEAR(h.rotation().determinant(), 1.0, 1e-12);
  EXPECT_TRUE(h.translation().isApprox(g.translation() + 0.02 * g.rotation().col(1)));
  const Pose f = flipped(g);
  EXPECT_TRUE(f.rotation().col(0).isApprox(g.rotation().col(0)));   // the same approach
  EXPECT_TRUE(f.rotation().col(1).isApprox(-g.rotation().col(1)));  // the fingers swapped
}

// thumb_shift puts the grasp point nearer the thumb's edge of the palm (the hand frame's -z): the
// frame moves along +z, the gripper's pose (no thumb) does not move.
TEST(ArmGrasp, TheThumbsShiftPutsTheGraspPointNearerTheThumb) {
  Pose g = poseAt(0.5, -0.2, 0.8);
  g.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0, 1, 1).normalized()));
  EXPECT_TRUE(effectorPose(Effector::kGripper, g, 0, 0.015).isApprox(g));
  const Pose centred = effectorPose(Effector::kHand, g, 0.0);
  const Pose shifted = effectorPose(Effector::kHand, g, 0.0, 0.015);
  EXPECT_TRUE(shifted.rotation().isApprox(centred.rotation()));
  // The grasp point (g's position, fixed in the world) in each hand frame.
  const Eigen::Vector3d in_centred = centred.inverse() * g.translation();
  const Eigen::Vector3d in_shifted = shifted.inverse() * g.translation();
  EXPECT_LT(in_centred.norm(), 1e-12);
  EXPECT_TRUE(in_shifted.isApprox(Eigen::Vector3d(0, 0, -0.015), 1e-9)) << in_shifted.transpose();
}

TEST(ArmGrasp, APlacedGraspComesDownOntoTheBlock) {
  const TopView v;
  std::string why;
  const auto placed = placeForArm(acrossTheBlock(), v.depth, v.camera,
                                  defaultGraspSettings(Effector::kGripper), 0.0, why);
  ASSERT_TRUE(placed.has_value()) << why;
  EXPECT_TRUE(why.empty());
  EXPECT_LT(placed->tcp.rotation().col(0).z(), -0.99);  // the approach points down
  // 2 cm beyond the block's top (z = 0.1), the opening the rectangle's plus the margins.
  EXPECT_NEAR(placed->tcp.translation().z(), 0.08, 0.003);
  EXPECT_NEAR(placed->opening, 0.09, 1e-9);  // 6.9 cm + 2 x 1.5 cm, within the stroke
}

TEST(ArmGrasp, WhatCannotBePlacedSaysWhy) {
  TopView v;
  v.depth.setTo(1.0f);  // nothing but the floor: the pads cannot reach down anything
  std::string why;
  EXPECT_FALSE(placeForArm(acrossTheBlock(), v.depth, v.camera,
                           defaultGraspSettings(Effector::kGripper), 0.0, why));
  EXPECT_THAT(why, ::testing::HasSubstr("the fingers cannot reach down"));
  ArmGraspSettings side = defaultGraspSettings(Effector::kHand);
  side.aim.approach = ApproachAxis::kSide;  // straight down there is no side to come from
  EXPECT_FALSE(placeForArm(acrossTheBlock(), TopView().depth, v.camera, side, 0.0, why));
  EXPECT_THAT(why, ::testing::HasSubstr("side wrap"));
  // A centre on the floor is the floor's with min_centre_height; the block's top (0.1 m) is not.
  ArmGraspSettings above = defaultGraspSettings(Effector::kGripper);
  above.min_centre_height = 0.01;
  EXPECT_FALSE(placeForArm(acrossTheBlock(), v.depth, v.camera, above, 0.0, why));
  EXPECT_THAT(why, ::testing::HasSubstr("centre is on the table"));
  EXPECT_TRUE(placeForArm(acrossTheBlock(), TopView().depth, v.camera, above, 0.0, why));
  above.min_centre_height = 0.15;
  EXPECT_FALSE(placeForArm(acrossTheBlock(), TopView().depth, v.camera, above, 0.0, why));
}

}  // namespace
}  // namespace orangesim::trial
