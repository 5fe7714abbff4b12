#include "grasp/jacquard.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "core/error.h"
#include "grasp/parse_number.h"

namespace orangesim::grasp {

GraspRect fromJacquard(double x, double y, double theta_deg, double opening, double jaw) {
  return {{y, x}, wrapAngle(-theta_deg * kPi / 180.0), opening, jaw};
}

std::string toJacquardLine(const GraspRect& g) {
  // An angle that is zero but for rounding (-1.27e-14 from a sum of steps) is written as 0,
  // positive: the reference code's "angle of exactly 0 is empty" reads it as what it means.
  double degrees = -g.angle * 180.0 / kPi;
  if (std::abs(degrees) < 1e-9) degrees = 0.0;
  return fmt::format("{:.10g};{:.10g};{:.10g};{:.10g};{:.10g}", g.center.col, g.center.row, degrees,
                     g.opening, g.jaw);
}

GraspRect parseJacquardLine(const std::string& line, const std::string& path, int line_number) {
  double v[5];
  int count = 0;
  std::stringstream fields(line);
  std::string field;
  while (std::getline(fields, field, ';')) {
    if (count == 5) {
      throw fileError(path, line_number, "expected 5 fields 'x;y;theta;opening;jaw', got more");
    }
    if (!internal::parseDouble(field, v[count]) || !std::isfinite(v[count])) {
      throw fileError(path, line_number,
                      "field " + std::to_string(count + 1) + " '" + internal::trimmed(field) +
                          "' is not a finite number");
    }
    ++count;
  }
  if (count != 5) {
    throw fileError(path, line_number,
                    "expected 5 fields 'x;y;theta;opening;jaw', got " + std::to_string(count));
  }
  const GraspRect g = fromJacquard(v[0], v[1], v[2], v[3], v[4]);
  const std::string problem = graspRectProblem(g);
  if (!problem.empty()) throw fileError(path, line_number, problem);
  return g;
}

std::vector<GraspRect> readJacquardGrasps(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw fileError(path, 0, "cannot open grasp file");
  std::vector<GraspRect> grasps;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (internal::trimmed(line).empty()) continue;
    grasps.push_back(parseJacquardLine(line, path, n));
  }
  return grasps;
}

void writeJacquardGrasps(const std::string& path, const std::vector<GraspRect>& grasps) {
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw fileError(path, 0, "cannot write grasp file");
  for (const auto& g : grasps) out << toJacquardLine(g) << '\n';
  if (!out.flush()) throw fileError(path, 0, "failed writing grasp file");
}

}  // namespace orangesim::grasp
