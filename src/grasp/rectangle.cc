#include "grasp/rectangle.h"

#include <cmath>

namespace orangesim::grasp {

double wrapAngle(double angle) {
  double a = std::fmod(angle + kPi / 2, kPi);
  if (a < 0) a += kPi;
  if (a >= kPi) a -= kPi;  // fmod can return pi itself after the correction above
  return a - kPi / 2;
}

double angleDifference(double a, double b) { return std::abs(wrapAngle(a - b)); }

Corners GraspRect::corners() const {
  // Unit vector of the opening axis in (row, col): angle is measured towards negative rows.
  const double dr = -std::sin(angle), dc = std::cos(angle);
  const double half_open = opening / 2, half_jaw = jaw / 2;
  const ImagePoint a{center.row - half_open * dr, center.col - half_open * dc};
  const ImagePoint b{center.row + half_open * dr, center.col + half_open * dc};
  // Jaw direction: the opening axis turned by +90 degrees in (row, col).
  const double jr = dc, jc = -dr;
  return {ImagePoint{a.row - half_jaw * jr, a.col - half_jaw * jc},
          ImagePoint{b.row - half_jaw * jr, b.col - half_jaw * jc},
          ImagePoint{b.row + half_jaw * jr, b.col + half_jaw * jc},
          ImagePoint{a.row + half_jaw * jr, a.col + half_jaw * jc}};
}

GraspRect GraspRect::fromCorners(const Corners& p) {
  GraspRect g;
  for (const auto& q : p) {
    g.center.row += q.row / 4;
    g.center.col += q.col / 4;
  }
  const double dr = p[1].row - p[0].row, dc = p[1].col - p[0].col;
  g.angle = wrapAngle(std::atan2(-dr, dc));
  g.opening = std::hypot(dr, dc);
  g.jaw = std::hypot(p[2].row - p[1].row, p[2].col - p[1].col);
  return g;
}

std::string graspRectProblem(const GraspRect& g) {
  if (!std::isfinite(g.center.row) || !std::isfinite(g.center.col) || !std::isfinite(g.angle) ||
      !std::isfinite(g.opening) || !std::isfinite(g.jaw)) {
    return "the rectangle is not finite (an infinite corner or field)";
  }
  if (!(g.opening > 0) || !(g.jaw > 0)) {
    return "the rectangle is collapsed (opening and jaw must be positive)";
  }
  return "";
}

Corners truncatedCorners(const GraspRect& g) {
  Corners c = g.corners();
  for (auto& p : c) p = {std::trunc(p.row), std::trunc(p.col)};
  return c;
}

GraspRect withTruncatedCorners(const GraspRect& g) {
  return GraspRect::fromCorners(truncatedCorners(g));
}

}  // namespace orangesim::grasp
