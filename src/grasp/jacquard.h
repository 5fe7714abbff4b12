// grasp: Jacquard's annotation format — one `<i>_<object>_grasps.txt` per image with a line
// `x;y;theta;opening;jaw` per grasp (pixels; x = column, y = row; theta in degrees, y down).
#pragma once

#include <string>
#include <vector>

#include "grasp/rectangle.h"

namespace orangesim::grasp {

// Jacquard's numbers to a rectangle: angle = -theta in radians, wrapped.
GraspRect fromJacquard(double x, double y, double theta_deg, double opening, double jaw);

// One line in Jacquard's format (no newline), 10 significant digits (1e-6 px at Jacquard's size).
std::string toJacquardLine(const GraspRect& g);

// Parses one line; throws Error naming `path` and `line_number` when it is not five finite
// numbers separated by ';' with positive opening and jaw.
GraspRect parseJacquardLine(const std::string& line, const std::string& path, int line_number);

// Reads a whole file (blank lines skipped); throws Error naming file and line on bad input.
std::vector<GraspRect> readJacquardGrasps(const std::string& path);

void writeJacquardGrasps(const std::string& path, const std::vector<GraspRect>& grasps);

}  // namespace orangesim::grasp
