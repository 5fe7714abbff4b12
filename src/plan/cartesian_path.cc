#include "plan/cartesian_path.h"

#include <algorithm>
#include <cmath>

namespace orangesim::plan {

std::optional<std::vector<JointVector>> straightPath(const KinematicChain& chain,
                                                     const JointVector& start, const Pose& from,
                                                     const Pose& to, double step, double max_jump) {
  const double length = (to.translation() - from.translation()).norm();
  const int steps = std::max(1, int(std::ceil(length / step)));
  const Eigen::Quaterniond qa(from.rotation()), qb(to.rotation());
  IkOptions ik;
  ik.restarts = 0;
  ik.iterations = 60;
  ik.max_solutions = 1;
  std::vector<JointVector> path{start};
  for (int i = 1; i <= steps; ++i) {
    const double s = double(i) / steps;
    Pose target = Pose::Identity();
    target.linear() = qa.slerp(s, qb).toRotationMatrix();
    target.translation() = (1 - s) * from.translation() + s * to.translation();
    const IkResult r = solveIk(chain, target, path.back(), ik);
    if (!r.reached() || (r.solutions.front() - path.back()).cwiseAbs().maxCoeff() > max_jump)
      return std::nullopt;
    path.push_back(r.solutions.front());
  }
  return path;
}

Trajectory evenlyTimed(const std::vector<JointVector>& path, double duration) {
  Trajectory t;
  for (std::size_t i = 0; i < path.size(); ++i) {
    t.times.push_back(path.size() > 1 ? duration * double(i) / double(path.size() - 1) : 0);
    t.points.push_back(path[i]);
  }
  return t;
}

}  // namespace orangesim::plan
