// sim (internal): Bullet's multibody constraint solver, with warm-started friction. Bullet warm
// starts a multibody contact's normal row but starts its two friction rows from zero every step,
// so the friction that carries a held object's weight is rebuilt by the iterations each step and
// the solver never reaches its residual stop while something is held. This solver starts each
// friction row from the impulse it ended the last step with, along the same (cached) direction.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>

namespace orangesim::sim::internal {

class WarmFrictionSolver : public btMultiBodyConstraintSolver {
 public:
  // factor: the fraction of the last step's friction impulse to start from; 0 starts from zero.
  void setFrictionWarmStart(double factor) { factor_ = btScalar(factor); }
  // Iterations run and islands solved since construction (statistics).
  long iterations() const { return iterations_; }
  long solves() const { return solves_; }

 protected:
  btScalar solveGroupCacheFriendlySetup(btCollisionObject** bodies, int num_bodies,
                                        btPersistentManifold** manifolds, int num_manifolds,
                                        btTypedConstraint** constraints, int num_constraints,
                                        const btContactSolverInfo& info,
                                        btIDebugDraw* debug) override;
  btScalar solveSingleIteration(int iteration, btCollisionObject** bodies, int num_bodies,
                                btPersistentManifold** manifolds, int num_manifolds,
                                btTypedConstraint** constraints, int num_constraints,
                                const btContactSolverInfo& info, btIDebugDraw* debug) override;

 private:
  void applyImpulse(btMultiBodySolverConstraint& row, btScalar impulse);
  btScalar factor_ = 0;
  long iterations_ = 0, solves_ = 0;
};

}  // namespace orangesim::sim::internal
