#include "sim/detail_link_responses.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>

namespace orangesim::sim::internal {

const LinkResponses::Basis& LinkResponses::basis(btMultiBody& body, int link) {
  ++calls_;
  Basis& b = bases_[{&body, link}];
  if (!b.positions.unchanged(body, tolerance_) || b.size != body.getNumDofs() + 6) {
    compute(body, link, b);
    b.positions.take(body);
  }
  b.last_used = calls_;
  return b;
}

void LinkResponses::compute(btMultiBody& body, int link, Basis& out) {
  out.size = body.getNumDofs() + 6;
  const btVector3 origin =
      link < 0 ? body.getBasePos() : body.getLink(link).m_cachedWorldTransform.getOrigin();
  const std::size_t n = std::size_t(out.size);
  out.jacobian.resize(6 * n);
  out.response.resize(6 * n);
  const btVector3 zero(0, 0, 0);
  for (int k = 0; k < 6; ++k) {
    btVector3 unit(0, 0, 0);
    unit[k % 3] = 1;
    const bool torque = k < 3;
    btScalar* jac = &out.jacobian[std::size_t(k) * n];
    body.fillConstraintJacobianMultiDof(link, origin, torque ? unit : zero, torque ? zero : unit,
                                        jac, scratch_r_, scratch_v_, scratch_m_);
    body.calcAccelerationDeltasMultiDof(jac, &out.response[std::size_t(k) * n], scratch_r_,
                                        scratch_v_);
  }
}

void LinkResponses::prune(long unused_calls) {
  for (auto it = bases_.begin(); it != bases_.end();) {
    it = calls_ - it->second.last_used > unused_calls ? bases_.erase(it) : std::next(it);
  }
}

}  // namespace orangesim::sim::internal
