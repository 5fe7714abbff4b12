// sim (internal): Bullet's multibody constraint solver, with warm-started contacts. Bullet starts
// a multibody contact's friction rows from zero every step, and its normal row too unless the
// right-hand side is within a factor of 2 of the last step's. So the normal and friction impulses
// that carry a held object are rebuilt by the iterations each step, and the solver never reaches
// its residual stop while something is held. This solver starts both from the impulses they ended
// the last step with, friction along the same (cached) directions and within the cone, and so are
// the spinning and rolling rows (one spinning and two rolling rows on each of up to 4 points per
// manifold), which Bullet stores nowhere: this solver keeps them per contact point.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <unordered_map>

class btManifoldPoint;

namespace orangesim::sim::internal {

class WarmContactSolver : public btMultiBodyConstraintSolver {
 public:
  // factor: the fraction of the last step's contact impulses to start from; 0: Bullet's way.
  void setContactWarmStart(double factor) { factor_ = btScalar(factor); }
  // The same for the spinning and rolling rows; 0 starts them from zero (Bullet's way).
  void setTorsionalWarmStart(double factor) { torsional_factor_ = btScalar(factor); }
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
  btScalar solveGroupCacheFriendlyFinish(btCollisionObject** bodies, int num_bodies,
                                         const btContactSolverInfo& info) override;

 private:
  // The spinning and two rolling impulses a contact point ended a step with, and its age then
  // (a point that is not older now is a new point in the same slot).
  struct TorsionalImpulses {
    int life = 0;
    btScalar impulse[3] = {0, 0, 0};
  };
  void warmStartTorsional(btMultiBodyConstraintArray& rows, int first_kind);
  void applyImpulse(btMultiBodySolverConstraint& row, btScalar impulse);
  // One body of a row: a multibody (its Jacobian and velocity slots) or a solver body.
  void applyToSide(btMultiBody* multibody, int jacobian, int velocities, int solver_body,
                   const btVector3& normal, const btVector3& angular, btScalar impulse);
  btScalar factor_ = 0, torsional_factor_ = 0;
  long iterations_ = 0, solves_ = 0;
  std::unordered_map<const btManifoldPoint*, TorsionalImpulses> torsional_;
};

}  // namespace orangesim::sim::internal
