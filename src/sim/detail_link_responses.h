// sim (internal): per multibody link, the Jacobians and responses of the six unit wrenches, from
// which every contact row on that link is a weighted sum. Bullet builds each contact row's
// Jacobian and response M^-1 J^T with a pass over the whole tree: a gripper finger holding a can
// has 4 contact points of 6 rows each (normal, two friction, spinning, two rolling), 48 passes
// over the 39-DoF robot in every step, and that was 45 % of the step.
#pragma once

#include <LinearMath/btAlignedObjectArray.h>
#include <LinearMath/btMatrix3x3.h>
#include <LinearMath/btVector3.h>
#include <map>
#include <utility>
#include <vector>

#include "sim/detail_configuration.h"

class btMultiBody;

namespace orangesim::sim::internal {

class LinkResponses {
 public:
  // A row's Jacobian is linear in the wrench it applies: a force f at point p with a torque t is
  // the torque t + (p - o) x f with the force f at the link's origin o. So is its response. The
  // unit wrenches act at the link's origin, so the basis moves with the link.
  struct Basis {
    int size = 0;                     // entries of one Jacobian: 6 base DoFs + joint DoFs
    std::vector<btScalar> jacobian;   // 6 x size: unit torques x, y, z, then unit forces x, y, z
    std::vector<btScalar> response;   // 6 x size: M^-1 J^T of each
    ConfigurationSnapshot positions;  // the configuration both were computed at
    long last_used = 0;
  };

  // The basis of a link depends on the configuration alone (the Jacobian on the link's pose, the
  // response on the articulated inertias), so it is reused while no position the two depend on
  // (ConfigurationSnapshot) moved more than `reuse_tolerance` (rad or m) since; 0 recomputes it
  // at every call. It assumes the multibody's masses and inertias stay as they were built.
  void setReuseTolerance(double tolerance) { tolerance_ = tolerance; }

  // `link` -1 is the base. Call it only after Bullet computed this step's articulated inertias
  // (in the solver's setup, as Bullet's own rows do).
  const Basis& basis(btMultiBody& body, int link);

  // Forgets links not asked for in the last `unused_calls` calls of basis(), so a body that left
  // the contact does not keep its memory.
  void prune(long unused_calls);

 private:
  void compute(btMultiBody& body, int link, Basis& out);

  double tolerance_ = 0;
  long calls_ = 0;
  std::map<std::pair<const btMultiBody*, int>, Basis> bases_;
  btAlignedObjectArray<btScalar> scratch_r_;
  btAlignedObjectArray<btVector3> scratch_v_;
  btAlignedObjectArray<btMatrix3x3> scratch_m_;
};

}  // namespace orangesim::sim::internal
