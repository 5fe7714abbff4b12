// Placing an image grasp in 3-D: the approach along the optical axis, the centre pixel's ray, into
// the surface against its normal, or level from the side, on an analytic depth image of a box
// standing on a floor.
#include "trial/placement.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace orangesim::trial {
namespace {

// A 10 cm deep, 6 cm wide, 20 cm tall box on the floor z = 0, its front face at x = 0.5.
const Eigen::AlignedBox3d kBox(Eigen::Vector3d(0.5, -0.03, 0.0), Eigen::Vector3d(0.6, 0.03, 0.2));

// Distance along a ray to the box (slab test) or the floor, whichever comes first.
double hit(const Eigen::Vector3d& from, const Eigen::Vector3d& dir) {
  double lo = 0, hi = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const double a = (kBox.min()[k] - from[k]) / dir[k], b = (kBox.max()[k] - from[k]) / dir[k];
    lo = std::max(lo, std::min(a, b));
    hi = std::min(hi, std::max(a, b));
  }
  const double floor = dir.z() < 0 ? -from.z() / dir.z() : std::numeric_limits<double>::infinity();
  return lo <= hi ? std::min(lo, floor) : floor;
}

struct Scene {
  render::Camera camera;
  cv::Mat depth;
};

// The box seen from `position`, looking at `target`.
Scene boxSceneFrom(const Eigen::Vector3d& position, const Eigen::Vector3d& target) {
  const render::CameraIntrinsics k =
      render::CameraIntrinsics::fromFieldOfView(320, 320, 60 * kPi / 180, 0.05, 5.0);
  Scene s{render::Camera(k, render::lookAt(position, target)), {}};
  s.depth = cv::Mat(k.height, k.width, CV_32F);
  const Pose w = s.camera.worldFromOptical();
  for (int r = 0; r < k.height; ++r)
    for (int c = 0; c < k.width; ++c) {
      const Eigen::Vector3d through = s.camera.deproject(c + 0.5, r + 0.5, 1.0);
      const Eigen::Vector3d dir = (through - w.translation()).normalized();
      const Eigen::Vector3d p = w.translation() + hit(w.translation(), dir) * dir;
      s.depth.at<float>(r, c) = float((w.inverse() * p).z());  // along the optical axis
    }
  return s;
}

// Seen from 45 degrees above, in front of the box.
Scene boxScene() { return boxSceneFrom({0.15, 0.0, 0.45}, {0.55, 0.0, 0.1}); }

// A rectangle centred where `point` projects, opening across the box (world y: image columns).
grasp::GraspRect rectAt(const Scene& s, const Eigen::Vector3d& point) {
  const Eigen::Vector3d px = s.camera.project(point);
  grasp::GraspRect g;
  g.center = {px.y() - 0.5, px.x() - 0.5};
  g.angle = 0;
  g.opening = 0.08 * s.camera.intrinsics().fx / px.z();
  g.jaw = 5;
  return g;
}

double degreesBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180 / kPi;
}

TEST(GraspFromRect, TheNormalApproachGoesIntoAWallSidewaysAndOntoATopFaceFromAbove) {
  const Scene s = boxScene();
  PlacementOptions o;
  o.plane_clearance = 0.01;
  const Eigen::Vector3d wall(0.5, 0.0, 0.1), top(0.55, 0.0, 0.2);
  PlacedGrasp g;
  ASSERT_TRUE(
      graspFromRect(rectAt(s, wall), s.depth, s.camera, o, g, {0.0, ApproachAxis::kSurfaceNormal}));
  EXPECT_LT(degreesBetween(g.tcp.rotation().col(0), {1, 0, 0}), 3.0);
  // Closing across the box (either way round: the fingers are alike).
  EXPECT_GT(std::abs(g.tcp.rotation().col(1).y()), std::cos(3 * kPi / 180));
  // The TCP goes `descent` past the wall, at the wall's height.
  EXPECT_NEAR(g.tcp.translation().x(), 0.5 + o.descent, 0.004);
  EXPECT_NEAR(g.tcp.translation().z(), 0.1, 0.004);

  ASSERT_TRUE(
      graspFromRect(rectAt(s, top), s.depth, s.camera, o, g, {0.0, ApproachAxis::kSurfaceNormal}));
  EXPECT_LT(degreesBetween(g.tcp.rotation().col(0), {0, 0, -1}), 3.0);
  EXPECT_NEAR(g.opening, 0.08, 0.002);

  // Along the ray, the same top grasp comes from the camera.
  ASSERT_TRUE(graspFromRect(rectAt(s, top), s.depth, s.camera, o, g, {0.0, ApproachAxis::kRay}));
  const Eigen::Vector3d ray = top - s.camera.worldFromOptical().translation();
  EXPECT_LT(degreesBetween(g.tcp.rotation().col(0), ray), 1.0);
}

// The side wrap: level, into the box's front at half its height, closing level across it.
TEST(GraspFromRect, TheSideApproachComesLevelIntoTheFrontAtHalfTheHeight) {
  const Scene s = boxScene();
  PlacementOptions o;
  PlacedGrasp g;
  GraspPlacement side{0.0, ApproachAxis::kSide};
  side.side_clearance = 0.03;
  // Whether the rectangle sits on the top face or high on the front, the wrap goes to the
  // front at half the height seen there.
  for (const Eigen::Vector3d& at :
       {Eigen::Vector3d(0.55, 0.0, 0.2), Eigen::Vector3d(0.5, 0.0, 0.16)}) {
    ASSERT_TRUE(graspFromRect(rectAt(s, at), s.depth, s.camera, o, g, side)) << at.transpose();
    EXPECT_LT(degreesBetween(g.tcp.rotation().col(0), {1, 0, 0}), 1.0);
    EXPECT_NEAR(std::abs(g.tcp.rotation().col(1).y()), 1.0, 1e-9);
    EXPECT_NEAR(g.tcp.translation().x(), 0.5 + o.descent, 0.003) << at.transpose();
    EXPECT_NEAR(g.tcp.translation().z(), at.z() / 2, 0.002) << at.transpose();
  }
  // A low object: the TCP stays side_clearance above the floor.
  side.side_clearance = 0.15;
  ASSERT_TRUE(graspFromRect(rectAt(s, {0.55, 0.0, 0.2}), s.depth, s.camera, o, g, side));
  EXPECT_NEAR(g.tcp.translation().z(), 0.15, 1e-9);
}

// side_height 0 wraps as low as side_clearance allows; side_centring moves the wrap from a
// rectangle near the box's edge to the middle of its 6 cm front.
TEST(GraspFromRect, TheSideWrapMayComeLowAndCentredOnTheObject) {
  const Scene s = boxScene();
  PlacementOptions o;
  PlacedGrasp g;
  GraspPlacement side{0.0, ApproachAxis::kSide};
  side.side_clearance = 0.03;
  side.side_height = 0;
  const Eigen::Vector3d near_edge(0.5, 0.022, 0.16);
  ASSERT_TRUE(graspFromRect(rectAt(s, near_edge), s.depth, s.camera, o, g, side));
  EXPECT_NEAR(g.tcp.translation().z(), 0.03, 1e-9);
  EXPECT_GT(g.tcp.translation().y(), 0.015);  // through the rectangle's centre
  side.side_centring = true;
  ASSERT_TRUE(graspFromRect(rectAt(s, near_edge), s.depth, s.camera, o, g, side));
  EXPECT_NEAR(g.tcp.translation().y(), 0.0, 0.005);
  EXPECT_NEAR(g.tcp.translation().x(), 0.5 + o.descent, 0.004);
  EXPECT_NEAR(g.tcp.translation().z(), 0.03, 1e-9);
}

// An object too low to wrap level at half its height is wrapped pitched down: the approach
// tilts by low_pitch, the closing stays level, and the line through half the height meets the
// front higher up. A tall one stays level.
TEST(GraspFromRect, TheSideApproachPitchesDownOnlyForLowObjects) {
  const Scene s = boxScene();
  PlacementOptions o;
  PlacedGrasp g;
  GraspPlacement side{0.0, ApproachAxis::kSide};
  side.low_pitch = 0.6;
  side.low_clearance = 0.05;
  side.side_clearance = 0.03;  // the 0.2 m box is more than twice that: level
  ASSERT_TRUE(graspFromRect(rectAt(s, {0.55, 0.0, 0.2}), s.depth, s.camera, o, g, side));
  EXPECT_LT(degreesBetween(g.tcp.rotation().col(0), {1, 0, 0}), 1.0);

  side.side_clearance = 0.15;  // now it is low
  ASSERT_TRUE(graspFromRect(rectAt(s, {0.55, 0.0, 0.2}), s.depth, s.camera, o, g, side));
  const Eigen::Vector3d pitched(std::cos(0.6), 0, -std::sin(0.6));
  EXPECT_LT(degreesBetween(g.tcp.rotation().col(0), pitched), 1.0);
  EXPECT_NEAR(std::abs(g.tcp.rotation().col(1).y()), 1.0, 1e-9);
  // Through (0.55, 0, 0.1), half the height at the centre (over low_clearance), down to the
  // front at x = 0.5; then `descent` on along the approach.
  const Eigen::Vector3d front(0.5, 0, 0.1 + 0.05 * std::tan(0.6));
  EXPECT_LT((g.tcp.translation() - (front + o.descent * pitched)).norm(), 0.004)
      << g.tcp.translation().transpose();
}

// A low object may be taken from above instead (low_from_above): straight down, the closing
// level, the TCP `descent` below its top; with side_centring over the middle of the top the
// camera sees within 5 cm of where the rectangle's centre fell (here 1 cm behind the top's front
// edge: the top within 5 cm of it spans x 0.5-0.56, whose middle is 0.53). A tall object is
// still wrapped level from the side.
TEST(GraspFromRect, ALowObjectMayBeTakenFromAboveOverTheMiddleOfItsTop) {
  const Scene s = boxScene();
  PlacementOptions o;
  PlacedGrasp g;
  GraspPlacement side{0.0, ApproachAxis::kSide};
  side.low_from_above = true;
  side.side_clearance = 0.03;  // the 0.2 m box is more than twice that: level
  const Eigen::Vector3d near_front(0.51, 0.0, 0.2);
  ASSERT_TRUE(graspFromRect(rectAt(s, near_front), s.depth, s.camera, o, g, side));
  EXPECT_LT(degreesBetween(g.tcp.rotation().col(0), {1, 0, 0}), 1.0);

  side.side_clearance = 0.15;  // now it is low: from above, through the rectangle's centre
  ASSERT_TRUE(graspFromRect(rectAt(s, near_front), s.depth, s.camera, o, g, side));
  EXPECT_LT(degreesBetween(g.tcp.rotation().col(0), {0, 0, -1}), 1.0);
  EXPECT_NEAR(g.tcp.rotation().col(1).z(), 0.0, 1e-9);
  EXPECT_NEAR(g.tcp.translation().x(), 0.51, 0.003);
  EXPECT_NEAR(g.tcp.translation().z(), 0.2 - o.descent, 0.002);

  side.side_centring = true;  // over the middle of the top it sees there
  ASSERT_TRUE(graspFromRect(rectAt(s, near_front), s.depth, s.camera, o, g, side));
  EXPECT_LT(degreesBetween(g.tcp.rotation().col(0), {0, 0, -1}), 1.0);
  EXPECT_NEAR(g.tcp.translation().x(), 0.53, 0.003) << g.tcp.translation().transpose();
  EXPECT_NEAR(g.tcp.translation().y(), 0.0, 0.003);
  EXPECT_NEAR(g.tcp.translation().z(), 0.2 - o.descent, 0.002);
}

// Straight down whatever the camera, the closing level: across the top from 45 degrees above, the
// opening and the TCP are those of the same grasp seen from straight above, where it is the
// optical-axis grasp.
TEST(GraspFromRect, TheVerticalApproachComesStraightDownWithTheClosingLevel) {
  PlacementOptions o;
  o.plane_clearance = 0.01;
  const Eigen::Vector3d top(0.55, 0.0, 0.2);
  const Scene tilted = boxScene(), above = boxSceneFrom({0.55, 0.0, 0.8}, top);
  PlacedGrasp g, h, axis;
  ASSERT_TRUE(graspFromRect(rectAt(tilted, top), tilted.depth, tilted.camera, o, g,
                            {0.0, ApproachAxis::kVertical}));
  ASSERT_TRUE(graspFromRect(rectAt(above, top), above.depth, above.camera, o, h,
                            {0.0, ApproachAxis::kVertical}));
  ASSERT_TRUE(graspFromRect(rectAt(above, top), above.depth, above.camera, o, axis,
                            {0.0, ApproachAxis::kOpticalAxis}));
  for (const PlacedGrasp* p : {&g, &h}) {
    EXPECT_LT(degreesBetween(p->tcp.rotation().col(0), {0, 0, -1}), 1e-6);
    EXPECT_GT(std::abs(p->tcp.rotation().col(1).y()), std::cos(1 * kPi / 180));
    EXPECT_NEAR(p->opening, 0.08, 0.002);
    EXPECT_NEAR(p->tcp.translation().z(), 0.2 - o.descent, 0.003);
    EXPECT_NEAR((p->tcp.translation() - axis.tcp.translation()).norm(), 0, 0.003);
  }
  EXPECT_NEAR(axis.opening, h.opening, 1e-3);
  // Turned 20 degrees in the tilted image, the closing still lies level.
  grasp::GraspRect turned = rectAt(tilted, top);
  turned.angle = 20 * kPi / 180;
  ASSERT_TRUE(
      graspFromRect(turned, tilted.depth, tilted.camera, o, g, {0.0, ApproachAxis::kVertical}));
  EXPECT_NEAR(g.tcp.rotation().col(1).z(), 0, 1e-9);
  EXPECT_GT(std::abs(g.tcp.rotation().col(1).x()), 0.1);
  // Over the floor beside the box: the pads cannot reach 1 cm down anything.
  EXPECT_FALSE(graspFromRect(rectAt(tilted, {0.55, 0.2, 0.0}), tilted.depth, tilted.camera, o, g,
                             {0.0, ApproachAxis::kVertical}));
}

// The level closing: across the image's rows from 45 degrees above, the closing is level and the
// approach is the optical axis; turned in the image, the closing stays level and the approach
// is the axis turned about the closing line's normal, no more; from straight above it is the
// optical-axis grasp.
TEST(GraspFromRect, TheLevelApproachKeepsTheClosingLevelAndTheAxisAsNearAsThatAllows) {
  PlacementOptions o;
  o.plane_clearance = 0.01;
  const Eigen::Vector3d top(0.55, 0.0, 0.2);
  const Scene tilted = boxScene(), above = boxSceneFrom({0.55, 0.0, 0.8}, top);
  const Eigen::Vector3d axis = tilted.camera.worldFromOptical().rotation().col(2);
  PlacedGrasp g;
  ASSERT_TRUE(graspFromRect(rectAt(tilted, top), tilted.depth, tilted.camera, o, g,
                            {0.0, ApproachAxis::kLevel}));
  EXPECT_LT(degreesBetween(g.tcp.rotation().col(0), axis), 1e-6);
  EXPECT_GT(std::abs(g.tcp.rotation().col(1).y()), std::cos(1 * kPi / 180));
  EXPECT_NEAR(g.opening, 0.08, 0.002);
  grasp::GraspRect turned = rectAt(tilted, top);
  turned.angle = 20 * kPi / 180;
  ASSERT_TRUE(
      graspFromRect(turned, tilted.depth, tilted.camera, o, g, {0.0, ApproachAxis::kLevel}));
  const Eigen::Vector3d approach = g.tcp.rotation().col(0), closing = g.tcp.rotation().col(1);
  EXPECT_NEAR(closing.z(), 0, 1e-9);
  EXPECT_NEAR(approach.dot(closing), 0, 1e-9);
  EXPECT_NEAR(approach.dot(axis), std::sqrt(1 - std::pow(axis.dot(closing), 2)), 1e-9);
  EXPECT_GT(degreesBetween(approach, axis), 1.0);  // turned, towards the vertical
  EXPECT_LT(approach.z(), axis.z());
  // From straight above: the optical-axis grasp.
  PlacedGrasp level, straight;
  ASSERT_TRUE(graspFromRect(rectAt(above, top), above.depth, above.camera, o, level,
                            {0.0, ApproachAxis::kLevel}));
  ASSERT_TRUE(graspFromRect(rectAt(above, top), above.depth, above.camera, o, straight,
                            {0.0, ApproachAxis::kOpticalAxis}));
  EXPECT_NEAR((level.tcp.translation() - straight.tcp.translation()).norm(), 0, 0.003);
  EXPECT_LT(degreesBetween(level.tcp.rotation().col(0), straight.tcp.rotation().col(0)), 1e-6);
  EXPECT_NEAR(level.opening, straight.opening, 1e-3);
  // A rectangle too narrow for the box: the pads' paths meet its top.
  grasp::GraspRect narrow = rectAt(tilted, top);
  narrow.opening *= 0.5;
  EXPECT_FALSE(
      graspFromRect(narrow, tilted.depth, tilted.camera, o, g, {0.0, ApproachAxis::kLevel}));
}

// A robot opens wider than the rectangle, within its stroke.
TEST(GraspFromRect, TheOpeningMarginWidensTheOpeningUpToTheStroke) {
  const Scene s = boxScene();
  PlacementOptions o;
  o.plane_clearance = 0.01;
  grasp::GraspRect rect = rectAt(s, {0.55, 0.0, 0.2});
  PlacedGrasp g;
  ASSERT_TRUE(graspFromRect(rect, s.depth, s.camera, o, g, {0.0, ApproachAxis::kRay, 0.003}));
  EXPECT_NEAR(g.opening, 0.08 + 0.006, 0.002);
  ASSERT_TRUE(graspFromRect(rect, s.depth, s.camera, o, g, {0.0, ApproachAxis::kRay, 0.02}));
  EXPECT_DOUBLE_EQ(g.opening, o.max_opening);
  // Too narrow for the box: the pads would land on it, unless the margin opens them past it.
  rect.opening *= 0.5;
  EXPECT_FALSE(graspFromRect(rect, s.depth, s.camera, o, g, {0.0, ApproachAxis::kRay, 0.0}));
  EXPECT_TRUE(graspFromRect(rect, s.depth, s.camera, o, g, {0.0, ApproachAxis::kRay, 0.025}));
}

TEST(GraspFromRect, TheFloorKeepsThePadsAboveItAndNoDepthIsNoGrasp) {
  const Scene s = boxScene();
  PlacementOptions o;
  o.plane_clearance = 0.01;
  PlacedGrasp g;
  // Low on the wall, from the camera: the pads' tips would go below the floor; the TCP stops
  // short along the approach so that they stay `plane_clearance` above it, but close to it.
  ASSERT_TRUE(graspFromRect(rectAt(s, {0.5, 0.0, 0.03}), s.depth, s.camera, o, g,
                            {0.0, ApproachAxis::kRay}));
  const Eigen::Vector3d tip = g.tcp.translation() + o.pad_reach * g.tcp.rotation().col(0);
  EXPECT_GE(tip.z(), o.plane_clearance - 1e-6);
  EXPECT_LT(tip.z(), o.plane_clearance + 0.01);
  // Wide pads, the approach tilted 45 degrees down: their lowest corner, not the middle of their
  // tips, stays above the floor (the robot gripper's 5 cm fingers pressed into the table and
  // could not close).
  o.pad_width = 0.05;
  for (ApproachAxis a : {ApproachAxis::kRay, ApproachAxis::kLevel}) {
    ASSERT_TRUE(graspFromRect(rectAt(s, {0.5, 0.0, 0.03}), s.depth, s.camera, o, g, {0.0, a}));
    const Eigen::Matrix3d r = g.tcp.rotation();
    const Eigen::Vector3d across = r.col(0).cross(r.col(1));
    ASSERT_GT(std::abs(across.z()), 0.5);  // the pads' width turned towards the floor
    double lowest = 1e9;
    for (double side : {-1.0, 1.0})
      for (double edge : {-0.025, 0.025})
        lowest = std::min(lowest, (g.tcp.translation() + o.pad_reach * r.col(0) +
                                   side * (g.opening / 2 + 0.01) * r.col(1) + edge * across)
                                      .z());
    EXPECT_GE(lowest, o.plane_clearance - 1e-6) << toString(a);
    EXPECT_LT(lowest, o.plane_clearance + 0.01) << toString(a);
  }
  cv::Mat empty = cv::Mat::zeros(s.depth.size(), CV_32F);
  EXPECT_FALSE(graspFromRect(rectAt(s, {0.5, 0.0, 0.1}), empty, s.camera, o, g,
                             {0.0, ApproachAxis::kSurfaceNormal}));
}

}  // namespace
}  // namespace orangesim::trial

namespace orangesim::trial {
namespace {

// The centre's depth is the median of the valid depths within 2 pixels: one stray pixel or a
// hole does not move it, and no valid depth at all gives 0.
TEST(CentreDepth, IsTheMedianOfTheValidDepthsAround) {
  cv::Mat depth(9, 9, CV_32F, cv::Scalar(0.5));
  depth.at<float>(4, 4) = 0.1f;  // a stray pixel
  depth.at<float>(4, 5) = 0;     // a hole
  depth.at<float>(3, 3) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FLOAT_EQ(float(centreDepth(depth, 4, 4)), 0.5f);
  EXPECT_FLOAT_EQ(float(centreDepth(depth, 4.4, 3.6)), 0.5f);  // rounded to the nearest pixel
  EXPECT_EQ(centreDepth(cv::Mat(9, 9, CV_32F, cv::Scalar(0)), 4, 4), 0);
  EXPECT_FLOAT_EQ(float(centreDepth(depth, -2, -2)), 0.5f);  // the corner's pixels inside
  EXPECT_EQ(centreDepth(depth, -5, -5), 0);                  // nothing inside
}

}  // namespace
}  // namespace orangesim::trial

namespace orangesim::trial {
namespace {

TEST(ApproachAxisNames, EveryApproachReadsBackFromItsName) {
  for (ApproachAxis a :
       {ApproachAxis::kOpticalAxis, ApproachAxis::kRay, ApproachAxis::kSurfaceNormal,
        ApproachAxis::kSide, ApproachAxis::kVertical, ApproachAxis::kLevel})
    EXPECT_EQ(approachAxisNamed(toString(a)), a) << toString(a);
  EXPECT_EQ(toString(ApproachAxis::kLevel), "level");
  EXPECT_FALSE(approachAxisNamed("sideways"));
}

}  // namespace
}  // namespace orangesim::trial
