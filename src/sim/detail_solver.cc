#include "sim/detail_solver.h"

#include <BulletCollision/NarrowPhaseCollision/btManifoldPoint.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>

namespace orangesim::sim::internal {

namespace {

// Stored torsional impulses of points no solve has touched for this many solves are dropped.
constexpr long kTorsionalMemory = 16;

// Calls f(row, point, kind) for torsional rows in the order they are added: one spinning row per
// point (kind 0), or two rolling rows per point (kinds 1 and 2).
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

btScalar WarmContactSolver::solveGroupCacheFriendlyFinish(btCollisionObject** bodies,
                                                          int num_bodies,
                                                          const btContactSolverInfo& info) {
  if (torsional_factor_ > 0) {
    // Islands are solved one after another: keep other islands' points, forget stale ones.
    auto store = [this](btMultiBodySolverConstraint& row, const btManifoldPoint& point, int kind) {
      TorsionalImpulses& t = torsional_[&point];
      if (t.solve != solves_) t = TorsionalImpulses{};
      t.life = point.getLifeTime();
      t.local_a = point.m_localPointA;
      t.local_b = point.m_localPointB;
      t.solve = solves_;
      t.impulse[kind] = row.m_appliedImpulse;
    };
    forEachTorsionalRow(m_multiBodySpinningFrictionContactConstraints, 0, store);
    forEachTorsionalRow(m_multiBodyTorsionalFrictionContactConstraints, 1, store);
    for (auto it = torsional_.begin(); it != torsional_.end();) {
      it = solves_ - it->second.solve > kTorsionalMemory ? torsional_.erase(it) : std::next(it);
    }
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
