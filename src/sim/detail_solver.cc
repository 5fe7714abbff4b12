#include "sim/detail_solver.h"

#include <BulletCollision/NarrowPhaseCollision/btManifoldPoint.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>

namespace orangesim::sim::internal {

btScalar WarmContactSolver::solveGroupCacheFriendlySetup(
    btCollisionObject** bodies, int num_bodies, btPersistentManifold** manifolds, int num_manifolds,
    btTypedConstraint** constraints, int num_constraints, const btContactSolverInfo& info,
    btIDebugDraw* debug) {
  const btScalar result = btMultiBodyConstraintSolver::solveGroupCacheFriendlySetup(
      bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints, info, debug);
  // The friction directions must be the ones the stored impulses were along.
  if (factor_ <= 0 || !(info.m_solverMode & SOLVER_ENABLE_FRICTION_DIRECTION_CACHING) ||
      !(info.m_solverMode & SOLVER_USE_2_FRICTION_DIRECTIONS))
    return result;
  for (int i = 0; i < m_multiBodyNormalContactConstraints.size(); ++i) {
    btMultiBodySolverConstraint& normal = m_multiBodyNormalContactConstraints[i];
    const auto* point = static_cast<const btManifoldPoint*>(normal.m_originalContactPoint);
    if (!point) continue;
    // Bullet warm starts a normal row only when its right-hand side is within a factor of 2 of
    // the last step's; a squeezed contact's often is not, and its impulse restarts from zero.
    if (normal.m_appliedImpulse == 0 && point->m_appliedImpulse > 0)
      applyImpulse(normal, factor_ * point->m_appliedImpulse);
    if (normal.m_appliedImpulse <= 0) continue;  // a new or separating contact
    const btScalar stored[2] = {point->m_appliedImpulseLateral1, point->m_appliedImpulseLateral2};
    for (int k = 0; k < 2; ++k) {
      btMultiBodySolverConstraint& row =
          m_multiBodyFrictionContactConstraints[normal.m_frictionIndex + k];
      // Within the cone of the normal's warm start; the iterations clamp it as they go.
      const btScalar bound = row.m_friction * normal.m_appliedImpulse;
      const btScalar impulse = btMax(-bound, btMin(bound, factor_ * stored[k]));
      if (impulse != 0) applyImpulse(row, impulse);
    }
  }
  if (torsional_factor_ > 0) {
    warmStartTorsional(m_multiBodySpinningFrictionContactConstraints, 0);
    warmStartTorsional(m_multiBodyTorsionalFrictionContactConstraints, 1);
  }
  return result;
}

namespace {

// Calls f(row, point, kind) for torsional rows in the order Bullet adds them: one spinning row
// per point (kind 0), or two rolling rows per point (kinds 1 and 2).
template <typename F>
void forEachTorsionalRow(btMultiBodyConstraintArray& rows, int first_kind, F f) {
  const btManifoldPoint* previous = nullptr;
  int kind = first_kind;
  for (int i = 0; i < rows.size(); ++i) {
    const auto* point = static_cast<const btManifoldPoint*>(rows[i].m_originalContactPoint);
    kind = (first_kind > 0 && point == previous) ? kind + 1 : first_kind;
    previous = point;
    if (point && kind <= 2) f(rows[i], *point, kind);
  }
}

}  // namespace

void WarmContactSolver::warmStartTorsional(btMultiBodyConstraintArray& rows, int first_kind) {
  forEachTorsionalRow(
      rows, first_kind,
      [this](btMultiBodySolverConstraint& row, const btManifoldPoint& point, int kind) {
        const auto it = torsional_.find(&point);
        if (it == torsional_.end() || point.getLifeTime() <= it->second.life) return;
        const btScalar normal =
            m_multiBodyNormalContactConstraints[row.m_frictionIndex].m_appliedImpulse;
        const btScalar bound = row.m_friction * btMax(btScalar(0), normal);
        const btScalar impulse =
            btMax(-bound, btMin(bound, torsional_factor_ * it->second.impulse[kind]));
        if (impulse != 0) applyImpulse(row, impulse);
      });
}

btScalar WarmContactSolver::solveGroupCacheFriendlyFinish(btCollisionObject** bodies,
                                                          int num_bodies,
                                                          const btContactSolverInfo& info) {
  torsional_.clear();
  if (torsional_factor_ > 0) {
    auto store = [this](btMultiBodySolverConstraint& row, const btManifoldPoint& point, int kind) {
      TorsionalImpulses& t = torsional_[&point];
      t.life = point.getLifeTime();
      t.impulse[kind] = row.m_appliedImpulse;
    };
    forEachTorsionalRow(m_multiBodySpinningFrictionContactConstraints, 0, store);
    forEachTorsionalRow(m_multiBodyTorsionalFrictionContactConstraints, 1, store);
  }
  return btMultiBodyConstraintSolver::solveGroupCacheFriendlyFinish(bodies, num_bodies, info);
}

btScalar WarmContactSolver::solveSingleIteration(int iteration, btCollisionObject** bodies,
                                                 int num_bodies, btPersistentManifold** manifolds,
                                                 int num_manifolds, btTypedConstraint** constraints,
                                                 int num_constraints,
                                                 const btContactSolverInfo& info,
                                                 btIDebugDraw* debug) {
  ++iterations_;
  if (iteration == 0) ++solves_;
  return btMultiBodyConstraintSolver::solveSingleIteration(iteration, bodies, num_bodies, manifolds,
                                                           num_manifolds, constraints,
                                                           num_constraints, info, debug);
}

// As the solver applies a row's impulse in its iterations (resolveSingleConstraintRowGeneric):
// into the solver's velocity deltas and the multibodies' own, or the rigid bodies'.
void WarmContactSolver::applyImpulse(btMultiBodySolverConstraint& row, btScalar impulse) {
  row.m_appliedImpulse = impulse;
  applyToSide(row.m_multiBodyA, row.m_jacAindex, row.m_deltaVelAindex, row.m_solverBodyIdA,
              row.m_contactNormal1, row.m_angularComponentA, impulse);
  applyToSide(row.m_multiBodyB, row.m_jacBindex, row.m_deltaVelBindex, row.m_solverBodyIdB,
              row.m_contactNormal2, row.m_angularComponentB, impulse);
}

void WarmContactSolver::applyToSide(btMultiBody* multibody, int jacobian, int velocities,
                                    int solver_body, const btVector3& normal,
                                    const btVector3& angular, btScalar impulse) {
  if (multibody) {
    btScalar* delta = &m_data.m_deltaVelocitiesUnitImpulse[jacobian];
    applyDeltaVee(delta, impulse, velocities, multibody->getNumDofs() + 6);
    multibody->applyDeltaVeeMultiDof2(delta, impulse);
  } else if (solver_body >= 0) {
    btSolverBody& body = m_tmpSolverBodyPool[solver_body];
    body.internalApplyImpulse(normal * body.internalGetInvMass(), angular, impulse);
  }
}

}  // namespace orangesim::sim::internal
