// sim (internal): a multibody's configuration, kept to tell whether what depends on it alone, such
// as a solver row's response M^-1 J^T or a link's contact Jacobian, can be reused.
#pragma once

#include <LinearMath/btScalar.h>
#include <vector>

class btMultiBody;

namespace orangesim::sim::internal {

// The positions a multibody's mass matrix and link Jacobians (world frame) depend on: the base
// pose (position, quaternion) and every joint position (rad or m), except, on a fixed base, those
// of prismatic joints with only prismatic or fixed joints between them and the base. Moving such a
// joint translates everything above it without turning it, which leaves the kinetic energy metric
// M and every link's Jacobian about its own origin unchanged (the torso lift of the robot, the
// x, y, z slides of a free end effector's mount). Only the entries of the fixed base's own six
// DoFs change, and those never move nor take an impulse.
class ConfigurationSnapshot {
 public:
  void take(const btMultiBody& body);
  // True when a snapshot was taken of `body` and no position differs from it by more than
  // `tolerance` now; a tolerance of 0 or less never matches (recompute every step).
  bool unchanged(const btMultiBody& body, double tolerance) const;

 private:
  std::vector<int> links_;        // the links whose positions count, in order
  std::vector<btScalar> values_;  // base pose, then those links' positions
};

}  // namespace orangesim::sim::internal
