#include "grasp/metric.h"

#include <cmath>

#include <gtest/gtest.h>

namespace orangesim::grasp {
namespace {

constexpr double kDeg = kPi / 180.0;

TEST(IouExact, KnownCases) {
  const GraspRect a{{100, 100}, 20 * kDeg, 60, 30};
  EXPECT_NEAR(iouExact(a, a), 1.0, 1e-12);
  GraspRect far = a;
  far.center.col += 500;
  EXPECT_DOUBLE_EQ(iouExact(a, far), 0.0);
  // A square rotated by 37 degrees against itself shifted by half a side along one of its
  // sides: overlap s^2/2, union 3s^2/2, IoU 1/3.
  const double s = 40, t = 37 * kDeg;
  const GraspRect sq{{200, 200}, t, s, s};
  GraspRect shifted = sq;
  shifted.center = {sq.center.row - s / 2 * std::sin(t), sq.center.col + s / 2 * std::cos(t)};
  EXPECT_NEAR(iouExact(sq, shifted), 1.0 / 3.0, 1e-12);
  // A rectangle inside another: area ratio.
  EXPECT_NEAR(iouExact(GraspRect{{0, 0}, 0, 40, 20}, GraspRect{{0, 0}, 0, 20, 10}), 0.25, 1e-12);
  // Two crossed rectangles 40 x 10: overlap 100, union 700.
  EXPECT_NEAR(iouExact(GraspRect{{0, 0}, 0, 40, 10}, GraspRect{{0, 0}, kPi / 2, 40, 10}),
              100.0 / 700.0, 1e-12);
}

TEST(IouRaster, CountsPixelsLikeTheReference) {
  const GraspRect a{{50, 50}, 0, 20, 10};  // 21 x 11 pixels
  EXPECT_NEAR(iouRaster(a, a), 1.0, 1e-12);
  GraspRect b = a;
  b.center.col += 10;  // overlap 11 columns of 21
  EXPECT_NEAR(iouRaster(a, b), 11.0 * 11 / (2 * 21 * 11 - 11 * 11), 1e-12);
  // Pixels at negative coordinates are dropped: a rectangle straddling 0 keeps its right part.
  const GraspRect edge{{0, 0}, 0, 20, 10};
  const GraspRect inside{{3, 5}, 0, 10, 4};
  EXPECT_NEAR(iouRaster(edge, inside), 55.0 / 66.0, 1e-12);
}

TEST(IouRaster, CloseToExactForLargeRectangles) {
  const GraspRect a{{300, 300}, 33 * kDeg, 200, 80};
  GraspRect b = a;
  b.center.row += 17;
  b.angle += 8 * kDeg;
  EXPECT_NEAR(iouRaster(a, b), iouExact(a, b), 0.01);
}

TEST(BestMatch, AngleLimitAndAnyGroundTruth) {
  const GraspRect pred{{100, 100}, 0, 60, 20};
  std::vector<GraspRect> truth{{{100, 100}, 40 * kDeg, 60, 20},   // too far in angle
                               {{100, 110}, 20 * kDeg, 60, 20},   // matches
                               {{100, 100}, 30 * kDeg, 60, 20}};  // exactly 30 degrees: allowed
  const Match m = bestMatch(pred, truth);
  EXPECT_GE(m.index, 1);
  EXPECT_GT(m.best_iou, 0.4);
  EXPECT_EQ(bestMatch(pred, {truth[0]}).index, -1);
  EXPECT_NEAR(bestMatch(pred, {truth[0]}).angle_diff, 40 * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(bestMatch(pred, {truth[0]}).best_iou, 0.0);
}

// GG-CNN truncates the corners of the truth it loads, never a prediction's: with the compat
// flag, a prediction equal to a fractional truth scores against the truncated one.
TEST(BestMatch, CompatTruncatesTheTruthOnly) {
  const GraspRect truth{{20.7, 30.7}, 0.0, 20.6, 10.6};
  MatchOptions o;
  o.compat_truncate_corners = true;
  const double iou = bestMatch(truth, {truth}, o).best_iou;
  EXPECT_LT(iou, 1.0);
  EXPECT_NEAR(iou, iouExact(truth, withTruncatedCorners(truth)), 1e-12);
  EXPECT_NEAR(bestMatch(truth, {truth}).best_iou, 1.0, 1e-12);
}

TEST(HitRule, StrictInclusiveAndFloor) {
  EXPECT_FALSE(isHit(0.25, 0.25, HitRule::kStrict));
  EXPECT_TRUE(isHit(0.25, 0.25, HitRule::kInclusive));
  EXPECT_TRUE(isHit(0.2501, 0.25, HitRule::kStrict));
  EXPECT_TRUE(isHit(0.259, 0.25, HitRule::kOrangeFloor));
  EXPECT_FALSE(isHit(0.2499, 0.25, HitRule::kOrangeFloor));
}

TEST(Accuracy, CountsAtEachThreshold) {
  Accuracy a;
  for (double iou : {0.0, 0.26, 0.31, 0.6}) a.add(iou);
  EXPECT_EQ(a.images, 4);
  EXPECT_DOUBLE_EQ(a.fraction(0), 0.75);
  EXPECT_DOUBLE_EQ(a.fraction(1), 0.5);
  EXPECT_DOUBLE_EQ(a.fraction(2), 0.25);
}

}  // namespace
}  // namespace orangesim::grasp
