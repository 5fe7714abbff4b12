#include "grasp/rectangle.h"

#include <cmath>

#include <gtest/gtest.h>

#include "grasp/jacquard.h"

namespace orangesim::grasp {
namespace {

constexpr double kDeg = kPi / 180.0;

TEST(WrapAngle, MapsIntoHalfOpenRange) {
  EXPECT_DOUBLE_EQ(wrapAngle(0.0), 0.0);
  EXPECT_NEAR(wrapAngle(kPi / 2), -kPi / 2, 1e-12);  // +90 deg is the same grasp as -90
  EXPECT_NEAR(wrapAngle(-kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrapAngle(100 * kDeg), -80 * kDeg, 1e-12);
  EXPECT_NEAR(wrapAngle(-100 * kDeg), 80 * kDeg, 1e-12);
  EXPECT_NEAR(wrapAngle(3 * kPi + 0.1), 0.1, 1e-12);
  for (double a = -10; a < 10; a += 0.37) {
    const double w = wrapAngle(a);
    EXPECT_GE(w, -kPi / 2);
    EXPECT_LT(w, kPi / 2);
    EXPECT_NEAR(std::remainder(w - a, kPi), 0.0, 1e-9);
  }
}

TEST(AngleDifference, IsSymmetricUnderHalfTurns) {
  EXPECT_NEAR(angleDifference(85 * kDeg, -85 * kDeg), 10 * kDeg, 1e-12);
  EXPECT_NEAR(angleDifference(0, kPi), 0, 1e-12);
  EXPECT_NEAR(angleDifference(10 * kDeg, 40 * kDeg), 30 * kDeg, 1e-12);
}

TEST(GraspRect, CornersRoundTrip) {
  for (double angle : {-89.0, -45.0, -30.0, 0.0, 12.5, 30.0, 60.0, 89.9}) {
    const GraspRect g{{120.5, 240.25}, angle * kDeg, 80.0, 20.0};
    const GraspRect back = GraspRect::fromCorners(g.corners());
    EXPECT_NEAR(back.center.row, g.center.row, 1e-9);
    EXPECT_NEAR(back.center.col, g.center.col, 1e-9);
    EXPECT_NEAR(angleDifference(back.angle, g.angle), 0, 1e-12) << angle;
    EXPECT_NEAR(back.opening, g.opening, 1e-9);
    EXPECT_NEAR(back.jaw, g.jaw, 1e-9);
  }
}

TEST(GraspRect, HorizontalOpeningAxisRunsAlongColumns) {
  const Corners c = GraspRect{{50, 50}, 0.0, 40, 10}.corners();
  // p0 -> p1 spans the opening along the columns, p1 -> p2 the jaw along the rows.
  EXPECT_NEAR(c[0].col, 30, 1e-12);
  EXPECT_NEAR(c[1].col, 70, 1e-12);
  EXPECT_NEAR(c[0].row, 45, 1e-12);
  EXPECT_NEAR(c[2].row, 55, 1e-12);
}

TEST(GraspRect, PositiveAngleTurnsTowardsSmallerRows) {
  const Corners c = GraspRect{{50, 50}, kPi / 2 - 1e-9, 40, 10}.corners();
  // Nearly vertical: p1 lies above p0 (smaller row).
  EXPECT_LT(c[1].row, c[0].row - 39);
}

TEST(Jacquard, ThetaIsNegatedBecauseRowsPointDown) {
  const GraspRect g = fromJacquard(300, 200, 30, 90, 20);
  EXPECT_DOUBLE_EQ(g.center.col, 300);
  EXPECT_DOUBLE_EQ(g.center.row, 200);
  EXPECT_NEAR(g.angle, -30 * kDeg, 1e-12);
  EXPECT_EQ(toJacquardLine(g), "300;200;30;90;20");
}

}  // namespace
}  // namespace orangesim::grasp
