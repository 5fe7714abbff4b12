// sim (internal): a multibody's configuration (base pose and joint positions) as a flat vector, to
// tell whether anything that depends on it alone, such as a solver row's response M^-1 J^T, can
// be reused.
#pragma once

#include <LinearMath/btScalar.h>
#include <vector>

class btMultiBody;

namespace orangesim::sim::internal {

// Base position (m), base orientation (quaternion) and every joint position (rad or m).
void snapshotConfiguration(const btMultiBody& body, std::vector<btScalar>& out);

// True when both snapshots have the same size and no entry differs by more than `tolerance`;
// a tolerance of 0 or less never matches (recompute every step).
bool sameConfiguration(const std::vector<btScalar>& a, const std::vector<btScalar>& b,
                       double tolerance);

}  // namespace orangesim::sim::internal
