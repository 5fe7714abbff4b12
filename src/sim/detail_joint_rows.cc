#include "sim/detail_joint_rows.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

namespace orangesim::sim::internal {

JointRows::JointRows(btMultiBody* body, int link, int rows, int type, double reuse_tolerance)
    : btMultiBodyConstraint(body, nullptr, link, -1, rows, false, type),
      reuse_tolerance_(reuse_tolerance),
      responses_(std::size_t(rows)) {}

void JointRows::finalizeMultiDof() {
  allocateJacobiansMultiDof();
  m_numDofsFinalized = m_jacSizeBoth;
  // The velocity vector holds 6 base DoFs, then each link's DoFs from its m_dofOffset.
  const int dof = 6 + m_bodyA->getLink(m_linkA).m_dofOffset;
  for (int r = 0; r < m_numRows; ++r) jacobianA(r)[dof] = btScalar(sign(r));
}

int JointRows::getIslandIdA() const {
  // Asked for every row in every step: find the collider that carries the island tag once.
  if (!island_collider_) {
    island_collider_ = m_bodyA->getLink(m_linkA).m_collider;
    if (!island_collider_) island_collider_ = m_bodyA->getBaseCollider();
    for (int i = 0; !island_collider_ && i < m_bodyA->getNumLinks(); ++i)
      island_collider_ = m_bodyA->getLink(i).m_collider;
    if (!island_collider_) return -1;
  }
  return island_collider_->getIslandTag();
}

void JointRows::addRow(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                       const btContactSolverInfo& info, int row, double velocity,
                       double position_error, double lower, double upper) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();  // the body's DoFs changed
  Response& cached = responses_[std::size_t(row)];
  btMultiBodySolverConstraint& r = rows.expandNonInitializing();
  if (!cached.positions.unchanged(*m_bodyA, reuse_tolerance_)) {
    // No body B: the solver's fixed body (no mass, no velocity) stands in for it.
    r.m_solverBodyIdA = data.m_fixedBodyId;
    r.m_solverBodyIdB = data.m_fixedBodyId;
    const btVector3 zero(0, 0, 0);
    fillMultiBodyConstraint(r, data, jacobianA(row), nullptr, zero, zero, zero, zero,
                            btScalar(position_error), info, btScalar(lower), btScalar(upper), false,
                            1, false, btScalar(velocity));
    r.m_orgConstraint = this;
    r.m_orgDofIndex = row;
    cached.positions.take(*m_bodyA);
    cached.row = r;
    const btScalar* unit = &data.m_deltaVelocitiesUnitImpulse[r.m_jacAindex];
    cached.unit_impulse.assign(unit, unit + m_jacSizeA);
    return;
  }
  // What fillMultiBodyConstraint does for a one-body row, with the stored response: claim the
  // body's slot of solver velocities, append the Jacobian and the response, set the right-hand
  // side from the current joint velocity.
  r = cached.row;
  r.m_solverBodyIdA = data.m_fixedBodyId;
  r.m_solverBodyIdB = data.m_fixedBodyId;
  r.m_deltaVelAindex = m_bodyA->getCompanionId();
  if (r.m_deltaVelAindex < 0) {
    r.m_deltaVelAindex = data.m_deltaVelocities.size();
    m_bodyA->setCompanionId(r.m_deltaVelAindex);
    data.m_deltaVelocities.resize(data.m_deltaVelocities.size() + m_jacSizeA);
  }
  r.m_jacAindex = data.m_jacobians.size();
  data.m_jacobians.resize(data.m_jacobians.size() + m_jacSizeA);
  data.m_deltaVelocitiesUnitImpulse.resize(data.m_deltaVelocitiesUnitImpulse.size() + m_jacSizeA);
  const btScalar* jac = jacobianA(row);
  btScalar rel_vel = 0;
  const btScalar* v = m_bodyA->getVelocityVector();
  for (int i = 0; i < m_jacSizeA; ++i) {
    data.m_jacobians[r.m_jacAindex + i] = jac[i];
    data.m_deltaVelocitiesUnitImpulse[r.m_jacAindex + i] = cached.unit_impulse[std::size_t(i)];
    rel_vel += v[i] * jac[i];
  }
  const btScalar positional = -btScalar(position_error) * info.m_erp / info.m_timeStep;
  r.m_rhs = (positional + btScalar(velocity) - rel_vel) * r.m_jacDiagABInv;
  r.m_rhsPenetration = 0;
  r.m_appliedImpulse = 0;
  r.m_appliedPushImpulse = 0;
  r.m_cfm = 0;
  r.m_lowerLimit = btScalar(lower);
  r.m_upperLimit = btScalar(upper);
}

JointVelocityMotor::JointVelocityMotor(btMultiBody* body, int link, double reuse_tolerance)
    : JointRows(body, link, 1, MULTIBODY_CONSTRAINT_1DOF_JOINT_MOTOR, reuse_tolerance) {
  m_maxAppliedImpulse = 0;
  finalizeMultiDof();
}

void JointVelocityMotor::setTarget(double velocity, double max_impulse) {
  target_velocity_ = velocity;
  m_maxAppliedImpulse = btScalar(max_impulse);
}

void JointVelocityMotor::createConstraintRows(btMultiBodyConstraintArray& rows,
                                              btMultiBodyJacobianData& data,
                                              const btContactSolverInfo& info) {
  if (m_maxAppliedImpulse <= 0) {
    m_data[0] = 0;  // no stale impulse for warm starting or lastImpulse()
    return;
  }
  addRow(rows, data, info, 0, target_velocity_, 0, -m_maxAppliedImpulse, m_maxAppliedImpulse);
}

JointLimit::JointLimit(btMultiBody* body, int link, double lower, double upper,
                       double reuse_tolerance)
    : JointRows(body, link, 2, MULTIBODY_CONSTRAINT_LIMIT, reuse_tolerance),
      lower_(lower),
      upper_(upper) {
  m_maxAppliedImpulse = BT_LARGE_FLOAT;
  finalizeMultiDof();
}

void JointLimit::createConstraintRows(btMultiBodyConstraintArray& rows,
                                      btMultiBodyJacobianData& data,
                                      const btContactSolverInfo& info) {
  const double q = m_bodyA->getJointPos(m_linkA);
  const double clearance[2] = {q - lower_, upper_ - q};  // negative: past the bound
  for (int row = 0; row < 2; ++row) {
    if (clearance[row] > 0) {
      m_data[row] = 0;
      continue;
    }
    addRow(rows, data, info, row, 0, clearance[row], 0, m_maxAppliedImpulse);
  }
}

}  // namespace orangesim::sim::internal
