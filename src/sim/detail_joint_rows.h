// sim (internal): solver rows that act on one joint of one multibody — a velocity servo and a
// joint limit. Bullet's own btMultiBodyJointMotor and btMultiBodyJointLimitConstraint name the
// multibody as both of their bodies, so the solver builds, updates and applies a second, all-zero
// Jacobian for every row; on the 39-DoF robot that doubled the cost of each motor, damping and
// limit row. These rows have no second body (the solver's fixed body stands in).
#pragma once

#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>
#include <vector>

#include "sim/detail_configuration.h"

class btMultiBodyLinkCollider;

namespace orangesim::sim::internal {

// Rows whose Jacobian is +1 or -1 on the joint's DoF and zero elsewhere.
//
// A row's response (the change of every velocity of the multibody per unit impulse, M^-1 J^T) is
// a pass over the whole multibody and was 40 % of a step of the robot at rest. It depends on the
// joint positions alone, so a row keeps it, and reuses it while no position it depends on
// (ConfigurationSnapshot) has moved more than `reuse_tolerance` (rad or m) since it was computed;
// 0 recomputes every step.
class JointRows : public btMultiBodyConstraint {
 public:
  void finalizeMultiDof() override;
  int getIslandIdA() const override;
  int getIslandIdB() const override { return getIslandIdA(); }
  void debugDraw(btIDebugDraw*) override {}

 protected:
  // `link` is the Bullet link index of a one-DoF (revolute or prismatic) joint of `body`; row r
  // pushes the joint in direction sign(r).
  JointRows(btMultiBody* body, int link, int rows, int type, double reuse_tolerance);
  virtual double sign(int row) const = 0;
  // Appends row `row`: drive the velocity along sign(row) to `velocity`, correcting
  // `position_error` (negative: penetration, corrected at the world's erp), with an impulse in
  // [lower, upper].
  void addRow(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
              const btContactSolverInfo& info, int row, double velocity, double position_error,
              double lower, double upper);

 private:
  struct Response {
    ConfigurationSnapshot positions;     // of the multibody when `row` was filled
    btMultiBodySolverConstraint row;     // as Bullet filled it then
    std::vector<btScalar> unit_impulse;  // M^-1 J^T then
  };
  double reuse_tolerance_;
  mutable const btMultiBodyLinkCollider* island_collider_ = nullptr;
  std::vector<Response> responses_;  // per row
};

class JointVelocityMotor : public JointRows {
 public:
  JointVelocityMotor(btMultiBody* body, int link, double reuse_tolerance);

  // Target joint velocity (rad/s or m/s) and the largest impulse of one step (N*m*s or N*s);
  // a zero bound takes the row out of the solver.
  void setTarget(double velocity, double max_impulse);
  // Impulse the row applied in the last step (N*m*s or N*s), signed along the joint.
  double lastImpulse() const { return double(m_data[0]); }

  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;

 private:
  double sign(int) const override { return 1; }
  double target_velocity_ = 0;
};

// Keeps a joint within [lower, upper]: a row exists only while the joint is at or past a bound.
class JointLimit : public JointRows {
 public:
  JointLimit(btMultiBody* body, int link, double lower, double upper, double reuse_tolerance);

  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;

 private:
  double sign(int row) const override { return row == 0 ? 1 : -1; }
  double lower_, upper_;
};

}  // namespace orangesim::sim::internal
