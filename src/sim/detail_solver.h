// sim (internal): Bullet's multibody constraint solver, with contact rows built from per-link
// responses and warm-started contacts.
//
// Contact rows. Bullet builds each multibody contact row with two passes over the whole tree (its
// Jacobian, then its response M^-1 J^T); this solver builds the rows of a link from that link's
// six unit-wrench responses (LinkResponses), reused while the multibody stays put. The rows are
// Bullet's own otherwise: the same kinds, order, error terms and bounds (its primary branch:
// friction directions from btPlaneSpace1 of the normal, rolling rows in the torsional array).
//
// Warm starting. Bullet starts a multibody contact's friction rows from zero every step, and its
// normal row too unless the right-hand side is within a factor of 2 of the last step's. So the
// impulses that carry a held object are rebuilt by the iterations each step, and the solver never
// reaches its residual stop while something is held. This solver starts both from the impulses
// they ended the last step with, friction along the same directions and within the cone, and so
// are the spinning and rolling rows (one spinning and two rolling rows on each of up to 4 points
// per manifold), which Bullet stores nowhere: this solver keeps them per contact point.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <unordered_map>

#include "sim/detail_link_responses.h"

class btManifoldPoint;
class btRigidBody;

namespace orangesim::sim::internal {

class WarmContactSolver : public btMultiBodyConstraintSolver {
 public:
  // factor: the fraction of the last step's contact impulses to start from; 0: Bullet's way.
  void setContactWarmStart(double factor) { factor_ = btScalar(factor); }
  // The same for the spinning and rolling rows; 0 starts them from zero (Bullet's way).
  void setTorsionalWarmStart(double factor) { torsional_factor_ = btScalar(factor); }
  // How far (rad or m) a multibody may move before its links' contact responses are recomputed.
  void setResponseReuseTolerance(double tolerance) { responses_.setReuseTolerance(tolerance); }
  // Iterations run and islands solved since construction (statistics).
  long iterations() const { return iterations_; }
  long solves() const { return solves_; }

 protected:
  void convertContacts(btPersistentManifold** manifolds, int num_manifolds,
                       const btContactSolverInfo& info) override;
  btScalar solveSingleIteration(int iteration, btCollisionObject** bodies, int num_bodies,
                                btPersistentManifold** manifolds, int num_manifolds,
                                btTypedConstraint** constraints, int num_constraints,
                                const btContactSolverInfo& info, btIDebugDraw* debug) override;
  btScalar solveGroupCacheFriendlyFinish(btCollisionObject** bodies, int num_bodies,
                                         const btContactSolverInfo& info) override;

 private:
  // One body of a contact: a multibody link (with its responses) or a solver body.
  struct ContactSide {
    btMultiBody* body = nullptr;
    int link = -1;
    const LinkResponses::Basis* basis = nullptr;
    int solver_body = -1;
    btRigidBody* rigid = nullptr;  // a solver body's dynamic rigid body, if any
    btVector3 origin;              // the link's or the solver body's origin (world)
  };
  enum class RowKind { kNormal, kFriction, kTorsional };

  ContactSide contactSide(btCollisionObject* object, const btContactSolverInfo& info);
  void convertArticulatedContact(btPersistentManifold& manifold, const btContactSolverInfo& info);
  // Appends a row to `rows`: a force along `direction` at the contact point (kNormal, kFriction)
  // or a torque about it (kTorsional), on body A, and its opposite on body B. `slot` is which
  // friction (0, 1) or torsional row (0 spinning, 1 and 2 rolling) of its point it is; the normal
  // row is friction_index's. Returns the row's index.
  int addContactRow(btMultiBodyConstraintArray& rows, RowKind kind, int slot, const ContactSide& a,
                    const ContactSide& b, btManifoldPoint& point, const btVector3& direction,
                    btScalar coefficient, int friction_index, const btContactSolverInfo& info);
  // One side's Jacobian and response (multibody) or angular component (solver body); adds its
  // share of J M^-1 J^T and of the relative velocity along the row.
  void fillSide(btMultiBodySolverConstraint& row, bool side_b, const ContactSide& s,
                const btVector3& point, RowKind kind, const btContactSolverInfo& info,
                btScalar& denominator, btScalar& relative_velocity);
  // The row's constraint force mixing and error reduction: the contact's own, then the world's.
  static void mixing(RowKind kind, const btManifoldPoint& point, const btContactSolverInfo& info,
                     btScalar& cfm, btScalar& erp);
  // The row's right-hand side and impulse bounds: remove the relative velocity along it and a
  // share (erp) of its error.
  void setRightHandSide(btMultiBodySolverConstraint& row, RowKind kind,
                        const btManifoldPoint& point, const btVector3& direction,
                        btScalar coefficient, btScalar erp, btScalar relative_velocity,
                        const btContactSolverInfo& info);
  // The impulse a new row starts from. Friction and torsional rows follow their normal row,
  // whose impulse bounds them.
  btScalar warmStartImpulse(const btMultiBodySolverConstraint& row, RowKind kind, int slot,
                            const btManifoldPoint& point, btScalar coefficient, int friction_index,
                            const btContactSolverInfo& info) const;
  // Warm-start impulses: the normal row's by Bullet's rule or, failing that, the stored one; a
  // spinning (kind 0) or rolling (1, 2) row's from what this solver stored, within `bound`.
  btScalar normalWarmStart(const btMultiBodySolverConstraint& row, const btManifoldPoint& point,
                           const btContactSolverInfo& info) const;
  btScalar torsionalWarmStart(const btManifoldPoint& point, int kind, btScalar bound) const;

  void applyImpulse(btMultiBodySolverConstraint& row, btScalar impulse);
  void applyToSide(btMultiBody* multibody, int jacobian, int velocities, int solver_body,
                   const btVector3& normal, const btVector3& angular, btScalar impulse);

  // The spinning and two rolling impulses a contact point ended a step with, its age then (a
  // point that is not older now is a new point in the same slot) and the solve that stored them.
  struct TorsionalImpulses {
    int life = 0;
    btVector3 local_a, local_b;  // where the point was on each body
    long solve = 0;
    btScalar impulse[3] = {0, 0, 0};
  };

  btScalar factor_ = 0, torsional_factor_ = 0;
  bool warm_contacts_ = false;  // factor_ > 0 and the solver mode keeps friction directions
  long iterations_ = 0, solves_ = 0;
  LinkResponses responses_;
  std::unordered_map<const btManifoldPoint*, TorsionalImpulses> torsional_;
};

}  // namespace orangesim::sim::internal
