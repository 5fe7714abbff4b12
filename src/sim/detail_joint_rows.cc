#include "sim/detail_joint_rows.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

namespace orangesim::sim::internal {

JointRows::JointRows(btMultiBody* body, int link, int rows, int type)
    : btMultiBodyConstraint(body, nullptr, link, -1, rows, false, type) {}

void JointRows::finalizeMultiDof() {
  allocateJacobiansMultiDof();
  m_numDofsFinalized = m_jacSizeBoth;
  // The velocity vector holds 6 base DoFs, then each link's DoFs from its m_dofOffset.
  const int dof = 6 + m_bodyA->getLink(m_linkA).m_dofOffset;
  for (int r = 0; r < m_numRows; ++r) jacobianA(r)[dof] = btScalar(sign(r));
}

int JointRows::getIslandIdA() const {
  if (const btMultiBodyLinkCollider* c = m_bodyA->getLink(m_linkA).m_collider)
    return c->getIslandTag();
  if (const btMultiBodyLinkCollider* c = m_bodyA->getBaseCollider()) return c->getIslandTag();
  for (int i = 0; i < m_bodyA->getNumLinks(); ++i) {
    if (const btMultiBodyLinkCollider* c = m_bodyA->getLink(i).m_collider) return c->getIslandTag();
  }
  return -1;
}

void JointRows::addRow(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                       const btContactSolverInfo& info, int row, double velocity,
                       double position_error, double lower, double upper) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();  // the body's DoFs changed
  btMultiBodySolverConstraint& r = rows.expandNonInitializing();
  // No body B: the solver's fixed body (no mass, no velocity) stands in for it.
  r.m_solverBodyIdA = data.m_fixedBodyId;
  r.m_solverBodyIdB = data.m_fixedBodyId;
  const btVector3 zero(0, 0, 0);
  fillMultiBodyConstraint(r, data, jacobianA(row), nullptr, zero, zero, zero, zero,
                          btScalar(position_error), info, btScalar(lower), btScalar(upper), false,
                          1, false, btScalar(velocity));
  r.m_orgConstraint = this;
  r.m_orgDofIndex = row;
}

JointVelocityMotor::JointVelocityMotor(btMultiBody* body, int link)
    : JointRows(body, link, 1, MULTIBODY_CONSTRAINT_1DOF_JOINT_MOTOR) {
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

JointLimit::JointLimit(btMultiBody* body, int link, double lower, double upper)
    : JointRows(body, link, 2, MULTIBODY_CONSTRAINT_LIMIT), lower_(lower), upper_(upper) {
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
