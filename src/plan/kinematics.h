// plan: kinematics of one serial URDF chain (the torso lift and an arm's seven joints, say) on
// Eigen: forward kinematics, the geometric Jacobian, and damped-least-squares inverse kinematics
// for a 6-D tool pose with joint limits and seeded random restarts. No Bullet here: the chain is
// read from the URDF once and evaluated in closed form, so planning can call it millions of times.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/pose.h"
#include "sim/urdf_loader.h"

namespace orangesim::plan {

using JointVector = Eigen::VectorXd;
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

// A moving joint of the chain; fixed joints between two moving ones are folded into `origin`.
struct ChainJoint {
  std::string name;
  Pose origin;           // the previous moving joint's frame (or the root) -> this joint's frame
  Eigen::Vector3d axis;  // unit, in this joint's frame
  bool prismatic = false;
  double lower = 0, upper = 0;  // rad or m
  double velocity = 0;          // rad/s or m/s
};

class KinematicChain {
 public:
  // The moving joints from link `root` down to link `tip` (which may hang below the last moving
  // joint on fixed joints, a tool frame). Throws orangesim::Error naming the URDF when `tip` does
  // not hang below `root`, or for a joint that is neither fixed, revolute nor prismatic.
  static KinematicChain fromUrdf(const sim::UrdfFile& urdf, const std::string& root,
                                 const std::string& tip);

  int dof() const { return int(joints_.size()); }
  const std::vector<ChainJoint>& joints() const { return joints_; }
  const std::string& root() const { return root_; }
  const std::string& tip() const { return tip_; }
  JointVector lowerLimits() const;
  JointVector upperLimits() const;
  bool withinLimits(const JointVector& q, double tolerance = 1e-9) const;
  // Throws orangesim::Error unless `q` has dof() entries.
  void requireJointCount(const JointVector& q) const;

  // The tip's pose in the root frame. `q` has dof() entries (throws Error otherwise).
  Pose forward(const JointVector& q) const;
  // The geometric Jacobian at the tip, in the root frame: rows 0-2 the tip's linear velocity,
  // rows 3-5 its angular velocity, per unit joint velocity. `tip_pose` receives forward(q).
  Jacobian jacobian(const JointVector& q, Pose* tip_pose = nullptr) const;

 private:
  std::string root_, tip_;
  std::vector<ChainJoint> joints_;
  Pose tip_offset_ = Pose::Identity();  // the last moving joint's frame -> the tip
};

struct IkOptions {
  int restarts = 30;                 // random starts after the given one
  int iterations = 150;              // damped least-squares steps per start
  double damping = 0.02;             // lambda of (J J^T + lambda^2 I)
  double position_tolerance = 5e-4;  // m
  double angle_tolerance = 5e-3;     // rad
  int max_solutions = 4;             // stop after this many distinct solutions
  // Stop after this many starts when none of them has converged (accepted or not): a target
  // that no start reaches is out of reach, and the remaining restarts would only confirm it.
  // 0: run every restart.
  int give_up_after = 0;
  double distinct = 0.2;  // rad (or m): solutions closer than this in every joint are one
  std::uint64_t seed = 1;
  // When set, a converged solution counts only if this accepts it (a collision check, say), so
  // that restarts go on looking for one that does.
  std::function<bool(const JointVector&)> accept;
};

struct IkResult {
  std::vector<JointVector> solutions;  // within limits and tolerances, the given start's first
  double best_position_error = 0;      // m, of the closest attempt (for "unreachable" reports)
  double best_angle_error = 0;         // rad
  int starts = 0;                      // starts tried (the given one included)
  bool reached() const { return !solutions.empty(); }
};

// Joint positions that put the chain's tip at `target` (root frame). The first start is `start`
// (clamped to the limits), then `restarts` seeded random ones; the same seed gives the same
// solutions. An unreachable target returns no solution and the best errors found.
IkResult solveIk(const KinematicChain& chain, const Pose& target, const JointVector& start,
                 const IkOptions& options = {});

// The 6-D error of `pose` against `target`: position (target - pose) and the rotation vector that
// turns `pose` into `target`, both in the root frame.
Eigen::Matrix<double, 6, 1> poseError(const Pose& pose, const Pose& target);

}  // namespace orangesim::plan
