#include "plan/planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include "core/error.h"

namespace orangesim::plan {
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// Uniform samples from a seeded stream: OMPL's own samplers draw from a process-wide seed.
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint64_t seed)
      : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(std::uint_fast32_t(seed * 2654435761u + 1));
  }
};

JointVector toVector(const ob::State* s, int dof) {
  JointVector q(dof);
  const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  for (int i = 0; i < dof; ++i) q[i] = r->values[i];
  return q;
}

std::string outOfLimits(const KinematicChain& chain, const JointVector& q) {
  for (int i = 0; i < chain.dof(); ++i) {
    const ChainJoint& j = chain.joints()[std::size_t(i)];
    if (!(q[i] >= j.lower && q[i] <= j.upper))
      return fmt::format("{} at {:.4f}, limits {:.4f} to {:.4f}", j.name, q[i], j.lower, j.upper);
  }
  return "";
}

ob::PlannerPtr makePlanner(const std::string& name, const ob::SpaceInformationPtr& si) {
  if (name == "rrtconnect") {
    auto p = std::make_shared<og::RRTConnect>(si);
    // A linear search is deterministic (GNAT picks pivots at random) and quick for small trees.
    p->setNearestNeighbors<ompl::NearestNeighborsLinear>();
    return p;
  }
  if (name == "rrt") {
    auto p = std::make_shared<og::RRT>(si);
    p->setNearestNeighbors<ompl::NearestNeighborsLinear>();
    return p;
  }
  if (name == "kpiece") return std::make_shared<og::KPIECE1>(si);
  if (name == "prm") return std::make_shared<og::PRM>(si);
  throw Error("plan: unknown planner '" + name + "' (rrtconnect, rrt, kpiece or prm)");
}

// Greedy shortcutting: from each kept waypoint, jump to the farthest one reachable in a straight
// line. Deterministic, and never longer than the planner's path.
std::vector<JointVector> shortcut(const KinematicChain& chain, const CollisionChecker& checker,
                                  const std::vector<JointVector>& path, double resolution) {
  std::vector<JointVector> out{path.front()};
  std::size_t at = 0;
  while (at + 1 < path.size()) {
    std::size_t next = at + 1;
    for (std::size_t j = path.size() - 1; j > at + 1; --j) {
      if (segmentIsFree(chain, checker, path[at], path[j], resolution)) {
        next = j;
        break;
      }
    }
    out.push_back(path[next]);
    at = next;
  }
  return out;
}

}  // namespace

const char* toString(PlanStatus s) {
  switch (s) {
    case PlanStatus::kSolved:
      return "solved";
    case PlanStatus::kStartOutOfLimits:
      return "start_out_of_limits";
    case PlanStatus::kStartInCollision:
      return "start_in_collision";
    case PlanStatus::kGoalOutOfLimits:
      return "goal_out_of_limits";
    case PlanStatus::kGoalInCollision:
      return "goal_in_collision";
    case PlanStatus::kTimeout:
      return "timeout";
  }
  return "?";
}

bool segmentIsFree(const KinematicChain& chain, const CollisionChecker& checker,
                   const JointVector& a, const JointVector& b, double resolution, Collision* why) {
  const double longest = (b - a).cwiseAbs().maxCoeff();
  const int steps = std::max(1, int(std::ceil(longest / resolution)));
  for (int k = 1; k <= steps; ++k) {
    const JointVector q = a + (b - a) * (double(k) / steps);
    if (!checker.isFree(chain, q, why)) return false;
  }
  return true;
}

PlanResult planMotion(const KinematicChain& chain, const CollisionChecker& checker,
                      const JointVector& start, const JointVector& goal, const PlanOptions& o) {
  if (start.size() != chain.dof() || goal.size() != chain.dof())
    throw Error(fmt::format("plan: start and goal need {} joint values, not {} and {}", chain.dof(),
                            start.size(), goal.size()));
  const auto began = std::chrono::steady_clock::now();
  PlanResult r;
  auto finish = [&](PlanStatus status, std::string detail) {
    r.status = status;
    r.detail = std::move(detail);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    return r;
  };
  Collision c;
  if (std::string why = outOfLimits(chain, start); !why.empty())
    return finish(PlanStatus::kStartOutOfLimits, why);
  if (!checker.isFree(chain, start, &c))
    return finish(PlanStatus::kStartInCollision, c.a + " touches " + c.b);
  if (std::string why = outOfLimits(chain, goal); !why.empty())
    return finish(PlanStatus::kGoalOutOfLimits, why);
  if (!checker.isFree(chain, goal, &c))
    return finish(PlanStatus::kGoalInCollision, c.a + " touches " + c.b);
  // Straight there when nothing is in the way: most reaches from a tucked arm are.
  if (segmentIsFree(chain, checker, start, goal, o.resolution)) {
    r.path = {start, goal};
    return finish(PlanStatus::kSolved, "");
  }

  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  auto space = std::make_shared<ob::RealVectorStateSpace>(chain.dof());
  ob::RealVectorBounds bounds(chain.dof());
  for (int i = 0; i < chain.dof(); ++i) {
    bounds.setLow(i, chain.joints()[std::size_t(i)].lower);
    bounds.setHigh(i, chain.joints()[std::size_t(i)].upper);
  }
  space->setBounds(bounds);
  const std::uint64_t seed = o.seed;
  space->setStateSamplerAllocator(
      [seed](const ob::StateSpace* s) { return std::make_shared<SeededSampler>(s, seed); });
  space->setup();
  space->setLongestValidSegmentFraction(o.resolution / space->getMaximumExtent());
  og::SimpleSetup setup(space);
  const int dof = chain.dof();
  setup.setStateValidityChecker([&chain, &checker, dof](const ob::State* s) {
    return checker.isFree(chain, toVector(s, dof));
  });
  ob::ScopedState<> from(space), to(space);
  for (int i = 0; i < dof; ++i) {
    from[i] = start[i];
    to[i] = goal[i];
  }
  setup.setStartAndGoalStates(from, to);
  setup.setPlanner(makePlanner(o.planner, setup.getSpaceInformation()));
  const ob::PlannerStatus solved = setup.solve(o.time_limit);
  if (solved != ob::PlannerStatus::EXACT_SOLUTION)
    return finish(PlanStatus::kTimeout, fmt::format("no path in {:.2f} s", o.time_limit));
  for (const ob::State* s : setup.getSolutionPath().getStates()) r.path.push_back(toVector(s, dof));
  if (o.simplify) r.path = shortcut(chain, checker, r.path, o.resolution);
  return finish(PlanStatus::kSolved, "");
}

JointVector Trajectory::at(double t) const {
  if (points.empty()) return {};
  if (t <= 0 || points.size() == 1) return points.front();
  if (t >= times.back()) return points.back();
  const std::size_t k =
      std::size_t(std::upper_bound(times.begin(), times.end(), t) - times.begin());
  const double f = (t - times[k - 1]) / std::max(1e-12, times[k] - times[k - 1]);
  return points[k - 1] + f * (points[k] - points[k - 1]);
}

Trajectory timePath(const KinematicChain& chain, const std::vector<JointVector>& path,
                    double speed_fraction) {
  if (!(speed_fraction > 0 && speed_fraction <= 1))
    throw Error(fmt::format("plan: the speed fraction must be in (0, 1], not {}", speed_fraction));
  Trajectory t;
  double now = 0;
  for (std::size_t k = 0; k < path.size(); ++k) {
    if (k > 0) {
      double slowest = 0;
      for (int i = 0; i < chain.dof(); ++i) {
        const double v = chain.joints()[std::size_t(i)].velocity * speed_fraction;
        slowest = std::max(slowest, std::abs(path[k][i] - path[k - 1][i]) / v);
      }
      now += slowest;
    }
    t.times.push_back(now);
    t.points.push_back(path[k]);
  }
  return t;
}

const std::vector<std::string>& plannerNames() {
  static const std::vector<std::string> names{"rrtconnect", "rrt", "kpiece", "prm"};
  return names;
}

}  // namespace orangesim::plan
