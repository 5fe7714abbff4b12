#include "sim/detail_configuration.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <cmath>

namespace orangesim::sim::internal {

void snapshotConfiguration(const btMultiBody& body, std::vector<btScalar>& out) {
  out.clear();
  const btVector3& p = body.getBasePos();
  const btQuaternion& r = body.getWorldToBaseRot();
  out.insert(out.end(), {p.x(), p.y(), p.z(), r.x(), r.y(), r.z(), r.w()});
  for (int i = 0; i < body.getNumLinks(); ++i) {
    const btScalar* q = body.getJointPosMultiDof(i);
    out.insert(out.end(), q, q + body.getLink(i).m_posVarCount);
  }
}

bool sameConfiguration(const std::vector<btScalar>& a, const std::vector<btScalar>& b,
                       double tolerance) {
  if (tolerance <= 0 || a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::abs(double(a[i]) - double(b[i])) > tolerance) return false;
  }
  return true;
}

}  // namespace orangesim::sim::internal
