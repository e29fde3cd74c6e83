#include "sim/joint_damping_constraint.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

namespace blaberus::sim {

// Against the world (no body B): a row against the link's parent would compute the response to a
// zero Jacobian through the whole tree for nothing.
JointDampingConstraint::JointDampingConstraint(btMultiBody* body, int link, double damping)
    : btMultiBodyConstraint(body, nullptr, link, -1, 1, false, MULTIBODY_CONSTRAINT_1DOF_JOINT_MOTOR), damping_(damping) {}

void JointDampingConstraint::finalizeMultiDof() {
  allocateJacobiansMultiDof();
  jacobianA(0)[6 + m_bodyA->getLink(m_linkA).m_dofOffset] = 1;  // the row's velocity is qdot itself
  m_numDofsFinalized = m_jacSizeBoth;
}

int JointDampingConstraint::getIslandIdA() const {
  const btMultiBodyLinkCollider* c = m_linkA < 0 ? m_bodyA->getBaseCollider() : m_bodyA->getLink(m_linkA).m_collider;
  if (!c) c = m_bodyA->getBaseCollider();
  return c ? c->getIslandTag() : -1;
}

void JointDampingConstraint::createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                                                  const btContactSolverInfo& info) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
  if (damping_ <= 0 || m_numDofsFinalized != m_jacSizeBoth) return;
  btMultiBodySolverConstraint& row = rows.expandNonInitializing();
  row.m_solverBodyIdA = data.m_fixedBodyId;
  row.m_solverBodyIdB = data.m_fixedBodyId;
  const btVector3 zero(0, 0, 0);
  const double qdot = fillMultiBodyConstraint(row, data, jacobianA(0), nullptr, zero, zero, zero, zero, 0, info, -SIMD_INFINITY,
                                              SIMD_INFINITY, false, 1, false, 0);
  row.m_orgConstraint = this;
  row.m_orgDofIndex = 0;
  // fillMultiBodyConstraint made a hard row, impulse -qdot / A with A = 1 / m_jacDiagABInv the
  // joint's inverse effective inertia. Softened by CFM the solver's fixed point is
  // -qdot / (A + CFM), which with CFM = 1 / (c dt) is -c dt qdot(t + dt).
  if (row.m_jacDiagABInv <= 0) return;
  const double inverse_inertia = 1.0 / row.m_jacDiagABInv;
  const double cfm = 1.0 / (damping_ * info.m_timeStep);
  row.m_jacDiagABInv = 1.0 / (inverse_inertia + cfm);
  row.m_rhs = -qdot * row.m_jacDiagABInv;
  row.m_cfm = cfm * row.m_jacDiagABInv;
}

}  // namespace blaberus::sim
