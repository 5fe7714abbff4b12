// plan: collision checking of robot configurations on a snapshot of the Bullet world. The
// robot's links are placed by closed-form kinematics (no stepping, the world is not touched) in a
// collision world of their own that shares the world's shapes, beside every other body and the
// static boxes as obstacles. Self-collision skips adjacent links. A margin keeps plans clear.
// Not thread-safe: a check places the robot's parts inside the checker, so each thread (each
// parallel trial) builds its own.
#pragma once

#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "plan/kinematics.h"
#include "sim/world.h"

namespace orangesim::plan {

struct CollisionOptions {
  double margin = 0.01;  // m: closer than this counts as a collision (at most 0.02, Bullet's
                         // contact-breaking threshold, up to which distances are reported)
};

// The first colliding pair a check found, for failure reasons ("arm_left_5_link" and "table").
struct Collision {
  std::string a, b;
  double distance = 0;  // m (negative: penetration)
};

class CollisionChecker {
 public:
  // A snapshot of `world` as it stands: the body `robot`'s joints keep their current positions
  // unless a query sets them; every other body and static box is an obstacle at its current
  // pose. Throws Error for an unknown robot name or margin out of range.
  CollisionChecker(const sim::World& world, const std::string& robot,
                   const CollisionOptions& options = {});
  ~CollisionChecker();
  CollisionChecker(const CollisionChecker&) = delete;
  CollisionChecker& operator=(const CollisionChecker&) = delete;

  // True when the robot with `chain`'s joints at `q` touches nothing (itself included) within
  // the margin. `why`, when given, receives the first collision found.
  bool isFree(const KinematicChain& chain, const JointVector& q, Collision* why = nullptr) const;
  // The same for the snapshot's own configuration.
  bool isFree(Collision* why = nullptr) const;

  // Lets a robot link touch an obstacle body (all its links), the fingers and the target object
  // during the final approach, say; `allow = false` forbids it again.
  void allowContact(const std::string& robot_link, const std::string& body, bool allow = true);

  // The robot's link poses (world frame, URDF link frames) with `chain` at `q`.
  std::vector<Pose> linkPoses(const KinematicChain& chain, const JointVector& q) const;
  const std::vector<std::string>& linkNames() const;
  // The robot's self-contacts in the snapshot, which self-collision checks leave out.
  const std::vector<Collision>& snapshotContacts() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace orangesim::plan
