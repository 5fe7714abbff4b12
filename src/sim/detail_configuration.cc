#include "sim/detail_configuration.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <algorithm>

namespace orangesim::sim::internal {

namespace {

constexpr std::size_t kBasePoseEntries = 7;

void basePose(const btMultiBody& body, btScalar* out) {
  const btVector3& p = body.getBasePos();
  const btQuaternion& r = body.getWorldToBaseRot();
  const btScalar pose[kBasePoseEntries] = {p.x(), p.y(), p.z(), r.x(), r.y(), r.z(), r.w()};
  std::copy(pose, pose + kBasePoseEntries, out);
}

}  // namespace

void ConfigurationSnapshot::take(const btMultiBody& body) {
  links_.clear();
  values_.resize(kBasePoseEntries);
  basePose(body, values_.data());
  // Bullet numbers a link after its parent, so one pass finds the translation-only prefix.
  std::vector<char> translates(std::size_t(body.getNumLinks()), 0);
  for (int i = 0; i < body.getNumLinks(); ++i) {
    const btMultibodyLink& link = body.getLink(i);
    const bool slides = link.m_jointType == btMultibodyLink::ePrismatic ||
                        link.m_jointType == btMultibodyLink::eFixed;
    translates[std::size_t(i)] = body.hasFixedBase() && slides &&
                                 (link.m_parent < 0 || translates[std::size_t(link.m_parent)]);
    if (translates[std::size_t(i)] || link.m_posVarCount == 0) continue;
    links_.push_back(i);
    const btScalar* q = body.getJointPosMultiDof(i);
    values_.insert(values_.end(), q, q + link.m_posVarCount);
  }
}

bool ConfigurationSnapshot::unchanged(const btMultiBody& body, double tolerance) const {
  if (tolerance <= 0 || values_.empty()) return false;
  const btScalar tol = btScalar(tolerance);
  btScalar pose[kBasePoseEntries];
  basePose(body, pose);
  for (std::size_t i = 0; i < kBasePoseEntries; ++i) {
    if (btFabs(pose[i] - values_[i]) > tol) return false;
  }
  std::size_t next = kBasePoseEntries;
  for (int link : links_) {
    if (link >= body.getNumLinks()) return false;
    const btScalar* q = body.getJointPosMultiDof(link);
    for (int k = 0; k < body.getLink(link).m_posVarCount; ++k) {
      if (next >= values_.size() || btFabs(q[k] - values_[next++]) > tol) return false;
    }
  }
  return next == values_.size();
}

}  // namespace orangesim::sim::internal
