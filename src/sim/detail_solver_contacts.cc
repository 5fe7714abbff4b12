// The contact rows of WarmContactSolver (see detail_solver.h): Bullet's multibody contact rows,
// each built from its links' unit-wrench responses instead of two passes over the tree.
#include <algorithm>

#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include "sim/detail_solver.h"

namespace orangesim::sim::internal {

namespace {

// Forget the responses of links that no contact asked for in this many calls.
constexpr long kResponseMemory = 1000;
// Bullet gives spinning and rolling rows to at most this many points of a manifold.
constexpr int kTorsionalPointsPerManifold = 4;

}  // namespace

void WarmContactSolver::convertContacts(btPersistentManifold** manifolds, int num_manifolds,
                                        const btContactSolverInfo& info) {
  warm_contacts_ = factor_ > 0 && (info.m_solverMode & SOLVER_ENABLE_FRICTION_DIRECTION_CACHING) &&
                   (info.m_solverMode & SOLVER_USE_2_FRICTION_DIRECTIONS);
  for (int i = 0; i < num_manifolds; ++i) {
    btPersistentManifold* m = manifolds[i];
    if (!btMultiBodyLinkCollider::upcast(m->getBody0()) &&
        !btMultiBodyLinkCollider::upcast(m->getBody1())) {
      convertContact(m, info);  // rigid bodies only: Bullet's rigid-body rows
    } else {
      convertArticulatedContact(*m, info);
    }
  }
  responses_.prune(kResponseMemory);
  // Bullet's conversion of the multibody constraints (joint rows, gears) and their warm start.
  btMultiBodyConstraintSolver::convertContacts(manifolds, 0, info);
}

WarmContactSolver::ContactSide WarmContactSolver::contactSide(btCollisionObject* object,
                                                              const btContactSolverInfo& info) {
  ContactSide s;
  if (const btMultiBodyLinkCollider* c = btMultiBodyLinkCollider::upcast(object)) {
    s.body = c->m_multiBody;
    s.link = c->m_link;
    s.basis = &responses_.basis(*s.body, s.link);
    s.origin = s.link < 0 ? s.body->getBasePos()
                          : s.body->getLink(s.link).m_cachedWorldTransform.getOrigin();
  } else {
    s.solver_body = getOrInitSolverBody(*object, info.m_timeStep);
    const btSolverBody& b = m_tmpSolverBodyPool[s.solver_body];
    s.rigid = b.m_originalBody;
    s.origin = b.getWorldTransform().getOrigin();
  }
  return s;
}

void WarmContactSolver::convertArticulatedContact(btPersistentManifold& manifold,
                                                  const btContactSolverInfo& info) {
  auto* object_a = const_cast<btCollisionObject*>(manifold.getBody0());
  auto* object_b = const_cast<btCollisionObject*>(manifold.getBody1());
  ContactSide a, b;
  bool sides_ready = false;
  int torsional_points = kTorsionalPointsPerManifold;
  const bool two_directions = info.m_solverMode & SOLVER_USE_2_FRICTION_DIRECTIONS;
  for (int j = 0; j < manifold.getNumContacts(); ++j) {
    btManifoldPoint& cp = manifold.getContactPoint(j);
    if (cp.getDistance() > manifold.getContactProcessingThreshold()) {
      cp.m_appliedImpulse = 0;  // no row: nothing to warm start from next step
      cp.m_prevRHS = 0;
      continue;
    }
    if (!sides_ready) {  // the responses only for manifolds that make rows
      a = contactSide(object_a, info);
      b = contactSide(object_b, info);
      sides_ready = true;
    }
    const int normal_index =
        addContactRow(m_multiBodyNormalContactConstraints, RowKind::kNormal, 0, a, b, cp,
                      cp.m_normalWorldOnB, cp.m_combinedFriction, -1, info);
    m_multiBodyNormalContactConstraints[normal_index].m_frictionIndex =
        m_multiBodyFrictionContactConstraints.size();

    btPlaneSpace1(cp.m_normalWorldOnB, cp.m_lateralFrictionDir1, cp.m_lateralFrictionDir2);
    cp.m_lateralFrictionDir1.normalize();
    cp.m_lateralFrictionDir2.normalize();
    if (torsional_points > 0) {
      if (cp.m_combinedSpinningFriction > 0) {
        addContactRow(m_multiBodySpinningFrictionContactConstraints, RowKind::kTorsional, 0, a, b,
                      cp, cp.m_normalWorldOnB, cp.m_combinedSpinningFriction, normal_index, info);
      }
      if (cp.m_combinedRollingFriction > 0) {
        for (btVector3* dir : {&cp.m_lateralFrictionDir1, &cp.m_lateralFrictionDir2}) {
          applyAnisotropicFriction(object_a, *dir,
                                   btCollisionObject::CF_ANISOTROPIC_ROLLING_FRICTION);
          applyAnisotropicFriction(object_b, *dir,
                                   btCollisionObject::CF_ANISOTROPIC_ROLLING_FRICTION);
        }
        for (int k = 1; k <= 2; ++k) {
          addContactRow(m_multiBodyTorsionalFrictionContactConstraints, RowKind::kTorsional, k, a,
                        b, cp, k == 1 ? cp.m_lateralFrictionDir1 : cp.m_lateralFrictionDir2,
                        cp.m_combinedRollingFriction, normal_index, info);
        }
      }
      --torsional_points;
    }
    for (int k = 0; k < (two_directions ? 2 : 1); ++k) {
      btVector3& dir = k == 0 ? cp.m_lateralFrictionDir1 : cp.m_lateralFrictionDir2;
      applyAnisotropicFriction(object_a, dir, btCollisionObject::CF_ANISOTROPIC_FRICTION);
      applyAnisotropicFriction(object_b, dir, btCollisionObject::CF_ANISOTROPIC_FRICTION);
      addContactRow(m_multiBodyFrictionContactConstraints, RowKind::kFriction, k, a, b, cp, dir,
                    cp.m_combinedFriction, normal_index, info);
    }
  }
}

int WarmContactSolver::addContactRow(btMultiBodyConstraintArray& rows, RowKind kind, int slot,
                                     const ContactSide& a, const ContactSide& b,
                                     btManifoldPoint& cp, const btVector3& direction,
                                     btScalar coefficient, int friction_index,
                                     const btContactSolverInfo& info) {
  const int index = rows.size();
  btMultiBodySolverConstraint& r = rows.expandNonInitializing();
  r.m_orgConstraint = nullptr;
  r.m_orgDofIndex = -1;
  r.m_frictionIndex = friction_index;
  r.m_originalContactPoint = &cp;
  r.m_multiBodyA = a.body;
  r.m_multiBodyB = b.body;
  r.m_linkA = a.link;
  r.m_linkB = b.link;
  r.m_solverBodyIdA = a.solver_body;
  r.m_solverBodyIdB = b.solver_body;
  r.m_friction = coefficient;
  const btScalar zero = 0;
  if (kind == RowKind::kTorsional) {
    r.m_contactNormal1 = btVector3(zero, zero, zero);
    r.m_contactNormal2 = btVector3(zero, zero, zero);
    r.m_relpos1CrossNormal = direction;
    r.m_relpos2CrossNormal = -direction;
  } else {
    r.m_contactNormal1 = direction;
    r.m_contactNormal2 = -direction;
    r.m_relpos1CrossNormal = (cp.getPositionWorldOnA() - a.origin).cross(direction);
    r.m_relpos2CrossNormal = -(cp.getPositionWorldOnB() - b.origin).cross(direction);
  }

  btScalar denominator = 0, relative_velocity = 0;
  fillSide(r, false, a, cp.getPositionWorldOnA(), kind, info, denominator, relative_velocity);
  fillSide(r, true, b, cp.getPositionWorldOnB(), kind, info, denominator, relative_velocity);

  btScalar cfm = info.m_globalCfm, erp = 0;
  mixing(kind, cp, info, cfm, erp);
  if (kind != RowKind::kTorsional) cfm /= info.m_timeStep;  // Bullet's torsional rows skip it

  const btScalar d = denominator + cfm;
  r.m_jacDiagABInv = d > SIMD_EPSILON ? info.m_sor / d : 0;  // 0: a singular row does nothing
  setRightHandSide(r, kind, cp, direction, coefficient, erp, relative_velocity, info);
  r.m_rhsPenetration = 0;
  r.m_cfm = cfm * r.m_jacDiagABInv;
  r.m_appliedImpulse = 0;
  r.m_appliedPushImpulse = 0;
  const btScalar impulse = warmStartImpulse(r, kind, slot, cp, coefficient, friction_index, info);
  if (impulse != 0) applyImpulse(rows[index], impulse);
  return index;
}

void WarmContactSolver::mixing(RowKind kind, const btManifoldPoint& cp,
                               const btContactSolverInfo& info, btScalar& cfm, btScalar& erp) {
  if (kind == RowKind::kNormal) {
    erp = info.m_erp2;
    if (cp.m_contactPointFlags &
        (BT_CONTACT_FLAG_HAS_CONTACT_CFM | BT_CONTACT_FLAG_HAS_CONTACT_ERP)) {
      if (cp.m_contactPointFlags & BT_CONTACT_FLAG_HAS_CONTACT_CFM) cfm = cp.m_contactCFM;
      if (cp.m_contactPointFlags & BT_CONTACT_FLAG_HAS_CONTACT_ERP) erp = cp.m_contactERP;
    } else if (cp.m_contactPointFlags & BT_CONTACT_FLAG_CONTACT_STIFFNESS_DAMPING) {
      const btScalar denom = btMax(SIMD_EPSILON, info.m_timeStep * cp.m_combinedContactStiffness1 +
                                                     cp.m_combinedContactDamping1);
      cfm = 1 / denom;
      erp = info.m_timeStep * cp.m_combinedContactStiffness1 / denom;
    }
  } else if (kind == RowKind::kFriction) {
    cfm = info.m_frictionCFM;
    erp = info.m_frictionERP;
  }
}

void WarmContactSolver::setRightHandSide(btMultiBodySolverConstraint& r, RowKind kind,
                                         const btManifoldPoint& cp, const btVector3& direction,
                                         btScalar coefficient, btScalar erp,
                                         btScalar relative_velocity,
                                         const btContactSolverInfo& info) {
  const btScalar zero = 0;
  btScalar velocity_error = -relative_velocity, positional_error = 0;
  if (kind == RowKind::kNormal) {
    const btScalar restitution =
        btMax(zero, restitutionCurve(relative_velocity, cp.m_combinedRestitution,
                                     info.m_restitutionVelocityThreshold));
    velocity_error += restitution;
    const btScalar distance = cp.getDistance() + info.m_linearSlop;
    if (distance > 0) {
      velocity_error -= distance / info.m_timeStep;  // close the gap within the step, no more
    } else {
      positional_error = -distance * erp / info.m_timeStep;
    }
    r.m_lowerLimit = 0;
    r.m_upperLimit = 1e10f;
  } else {
    if (kind == RowKind::kFriction && (cp.m_contactPointFlags & BT_CONTACT_FLAG_FRICTION_ANCHOR)) {
      // An anchored point is pulled back to where it first touched.
      const btScalar drift = (cp.getPositionWorldOnA() - cp.getPositionWorldOnB()).dot(direction);
      positional_error = -drift * erp / info.m_timeStep;
    }
    r.m_lowerLimit = -coefficient;
    r.m_upperLimit = coefficient;
  }
  r.m_rhs = (positional_error + velocity_error) * r.m_jacDiagABInv;
}

btScalar WarmContactSolver::warmStartImpulse(const btMultiBodySolverConstraint& r, RowKind kind,
                                             int slot, const btManifoldPoint& cp,
                                             btScalar coefficient, int friction_index,
                                             const btContactSolverInfo& info) const {
  const btScalar zero = 0;
  btScalar impulse = 0;
  if (kind == RowKind::kNormal) {
    impulse = normalWarmStart(r, cp, info);
  } else if (warm_contacts_) {
    const btScalar normal = m_multiBodyNormalContactConstraints[friction_index].m_appliedImpulse;
    const btScalar bound = coefficient * btMax(zero, normal);
    if (kind == RowKind::kTorsional) {
      impulse = torsionalWarmStart(cp, slot, bound);
    } else if (normal > 0) {
      const btScalar stored = slot == 0 ? cp.m_appliedImpulseLateral1 : cp.m_appliedImpulseLateral2;
      impulse = btMax(-bound, btMin(bound, factor_ * stored));
    }
  }
  return impulse;
}

void WarmContactSolver::fillSide(btMultiBodySolverConstraint& row, bool side_b,
                                 const ContactSide& s, const btVector3& point, RowKind kind,
                                 const btContactSolverInfo& info, btScalar& denominator,
                                 btScalar& relative_velocity) {
  const btVector3& normal = side_b ? row.m_contactNormal2 : row.m_contactNormal1;
  const btVector3& cross = side_b ? row.m_relpos2CrossNormal : row.m_relpos1CrossNormal;
  btVector3& angular = side_b ? row.m_angularComponentB : row.m_angularComponentA;
  if (s.body) {
    // The row's wrench at the link's origin; torsional rows have no force.
    const LinkResponses::Basis& basis = *s.basis;
    const btVector3 torque = kind == RowKind::kTorsional ? cross : (point - s.origin).cross(normal);
    const btScalar w[6] = {torque.x(), torque.y(), torque.z(), normal.x(), normal.y(), normal.z()};
    int& velocities = side_b ? row.m_deltaVelBindex : row.m_deltaVelAindex;
    velocities = s.body->getCompanionId();
    if (velocities < 0) {  // the first row on this multibody claims its slot of solver velocities
      velocities = m_data.m_deltaVelocities.size();
      s.body->setCompanionId(velocities);
      m_data.m_deltaVelocities.resize(velocities + basis.size);
    }
    int& jacobian = side_b ? row.m_jacBindex : row.m_jacAindex;
    jacobian = m_data.m_jacobians.size();
    m_data.m_jacobians.resize(jacobian + basis.size);
    m_data.m_deltaVelocitiesUnitImpulse.resize(jacobian + basis.size);
    btScalar* jac = &m_data.m_jacobians[jacobian];
    btScalar* response = &m_data.m_deltaVelocitiesUnitImpulse[jacobian];
    const btScalar* v = s.body->getVelocityVector();
    const std::size_t n = std::size_t(basis.size);
    // Wrench by wrench, so that the inner loops run over contiguous entries (and vectorise).
    std::fill(jac, jac + n, btScalar(0));
    std::fill(response, response + n, btScalar(0));
    for (std::size_t k = 0; k < 6; ++k) {
      if (w[k] == 0) continue;  // a torsional row has no force, an axis-aligned one few terms
      const btScalar* basis_jac = &basis.jacobian[k * n];
      const btScalar* basis_response = &basis.response[k * n];
      for (std::size_t i = 0; i < n; ++i) {
        jac[i] += w[k] * basis_jac[i];
        response[i] += w[k] * basis_response[i];
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      denominator += jac[i] * response[i];
      relative_velocity += v[i] * jac[i];
    }
    return;
  }
  const btRigidBody* rb = s.rigid;
  angular =
      rb ? rb->getInvInertiaTensorWorld() * cross * rb->getAngularFactor() : btVector3(0, 0, 0);
  if (!rb) return;  // a static body: no mass, no velocity
  if (kind == RowKind::kTorsional) {
    denominator += (rb->getInvInertiaTensorWorld() * cross).dot(cross);
    relative_velocity += cross.dot(m_tmpSolverBodyPool[s.solver_body].m_angularVelocity);
    return;
  }
  const btVector3 rel = point - s.origin;
  denominator += rb->getInvMass() + normal.dot(angular.cross(rel));
  const btScalar dt = info.m_timeStep;
  relative_velocity += (rb->getVelocityInLocalPoint(rel) +
                        (rb->getInvInertiaTensorWorld() * rb->getTotalTorque() * dt).cross(rel) +
                        rb->getTotalForce() * rb->getInvMass() * dt)
                           .dot(normal);
}

btScalar WarmContactSolver::normalWarmStart(const btMultiBodySolverConstraint& row,
                                            const btManifoldPoint& cp,
                                            const btContactSolverInfo& info) const {
  btScalar impulse = 0;
  if ((info.m_solverMode & SOLVER_USE_ARTICULATED_WARMSTARTING) && btFabs(cp.m_prevRHS) > 1e-5f &&
      cp.m_prevRHS < 2 * row.m_rhs && row.m_rhs < 2 * cp.m_prevRHS) {
    // Bullet's rule: the last impulse, scaled by how the right-hand side changed.
    impulse = btMax(btScalar(0), cp.m_appliedImpulse / cp.m_prevRHS * row.m_rhs *
                                     info.m_articulatedWarmstartingFactor);
  }
  // A squeezed contact's right-hand side often changes more than that: start from the impulse.
  if (impulse == 0 && warm_contacts_ && cp.m_appliedImpulse > 0)
    impulse = factor_ * cp.m_appliedImpulse;
  return impulse;
}

btScalar WarmContactSolver::torsionalWarmStart(const btManifoldPoint& point, int kind,
                                               btScalar bound) const {
  if (torsional_factor_ <= 0) return 0;
  const auto it = torsional_.find(&point);
  if (it == torsional_.end() || point.getLifeTime() <= it->second.life) return 0;
  if ((point.m_localPointA - it->second.local_a).length2() > 1e-6f ||
      (point.m_localPointB - it->second.local_b).length2() > 1e-6f)
    return 0;
  return btMax(-bound, btMin(bound, torsional_factor_ * it->second.impulse[kind]));
}

}  // namespace orangesim::sim::internal
