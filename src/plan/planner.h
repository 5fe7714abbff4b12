// plan: OMPL planning of one arm's joint-space motion (the torso lift and seven arm joints) between
// two configurations, collision-checked on a snapshot of the world; the path is shortened and
// timed within the URDF's velocity limits. A goal that cannot be reached gives a reason (start or
// goal out of limits or in collision, timeout), never a hang: every plan has a time limit.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "plan/collision.h"
#include "plan/kinematics.h"

namespace orangesim::plan {

struct PlanOptions {
  std::string planner = "rrtconnect";  // one of plannerNames() (OMPL's)
  double time_limit = 1.0;             // s of planning, then "timeout"
  double resolution = 0.02;  // rad (or m): the largest joint step between collision checks
  bool simplify = true;      // shortcut the path (greedily, deterministic)
  std::uint64_t seed = 1;    // OMPL's samples; the same seed gives the same path
};

enum class PlanStatus {
  kSolved,
  kStartOutOfLimits,
  kStartInCollision,
  kGoalOutOfLimits,
  kGoalInCollision,
  kTimeout,
};
const char* toString(PlanStatus s);  // "solved", "start_in_collision", ...

struct PlanResult {
  PlanStatus status = PlanStatus::kTimeout;
  std::string detail;             // the colliding pair, the joint out of limits
  std::vector<JointVector> path;  // start ... goal, when solved
  double seconds = 0;             // wall time of planning and simplifying
  bool solved() const { return status == PlanStatus::kSolved; }
};

// Plans `chain`'s joints from `start` to `goal` in `checker`'s world. Throws Error for an unknown
// planner name or vectors of the wrong size.
PlanResult planMotion(const KinematicChain& chain, const CollisionChecker& checker,
                      const JointVector& start, const JointVector& goal,
                      const PlanOptions& options = {});

// True when the straight joint-space segment from `a` to `b` is free at `resolution`.
bool segmentIsFree(const KinematicChain& chain, const CollisionChecker& checker,
                   const JointVector& a, const JointVector& b, double resolution,
                   Collision* why = nullptr);

// A path timed so that no joint exceeds `speed_fraction` of its URDF velocity limit, with linear
// motion between waypoints (each segment as long as its slowest joint needs).
struct Trajectory {
  std::vector<double> times;  // s, from 0
  std::vector<JointVector> points;
  double duration() const { return times.empty() ? 0 : times.back(); }
  JointVector at(double t) const;  // clamped to [0, duration]
};
Trajectory timePath(const KinematicChain& chain, const std::vector<JointVector>& path,
                    double speed_fraction = 0.5);

// The planners PlanOptions::planner may name: rrtconnect, rrt, kpiece, prm.
const std::vector<std::string>& plannerNames();

}  // namespace orangesim::plan
