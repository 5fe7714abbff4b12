// grasp: the grasp rectangle (centre, angle, opening, jaw) and its corners, in image pixels;
// the conventions every other grasp/ file and the datasets share (ORANGE.md "Conventions").
#pragma once

#include <array>
#include <string>

#include "core/units.h"

namespace orangesim::grasp {

// A point in image space: row and column in pixels, 0-based, row pointing down.
struct ImagePoint {
  double row = 0.0;
  double col = 0.0;
};

// Corners p0..p3 of a grasp rectangle; p0->p1 is the opening axis, p1->p2 the jaw.
using Corners = std::array<ImagePoint, 4>;

// Wraps an angle (radians) into [-pi/2, pi/2): antipodal grasps are symmetric under a half turn.
double wrapAngle(double angle);

// |wrapAngle(a - b)|, in [0, pi/2]: how far apart two grasp orientations are.
double angleDifference(double a, double b);

// An oriented grasp rectangle in image pixels. `angle` is the opening axis measured from the
// column axis towards negative rows (counter-clockwise on screen), wrapped to [-pi/2, pi/2);
// `opening` is the length along that axis (the gripper's opening), `jaw` the length across it.
struct GraspRect {
  ImagePoint center;
  double angle = 0.0;    // radians
  double opening = 0.0;  // pixels
  double jaw = 0.0;      // pixels

  Corners corners() const;
  // The inverse of corners(): centre = mean of the corners, angle from p1 - p0,
  // opening = |p1 - p0|, jaw = |p2 - p1|.
  static GraspRect fromCorners(const Corners& corners);
};

// Why a rectangle read from a file is not a grasp ("" when it is one): a centre or angle that is
// not a finite number, or an opening or jaw that is not positive (a rectangle collapsed to a
// line or a point). The Jacquard and Cornell readers share it, so both formats refuse the same.
std::string graspRectProblem(const GraspRect& g);

// The rectangle's corners truncated to integers, as GG-CNN's code stores them (no longer a
// rectangle's in general), and the rectangle through them.
Corners truncatedCorners(const GraspRect& g);
GraspRect withTruncatedCorners(const GraspRect& g);

}  // namespace orangesim::grasp
