#pragma once
// Viscous joint damping, tau = -c qdot, solved inside Bullet's step for a joint whose effective
// inertia is too small for an explicit torque (sim/bullet_world.cpp chooses, per joint).
//
// Added explicitly, the damping is stable only while c dt / I < 2 for the joint's effective
// inertia I; the front tibia's is small enough that 0.4 N m s/rad at a 2 ms step turns the FT
// joints at 60 rad/s within 0.3 s. As a soft velocity constraint, one row per joint with the
// constraint force mixing CFM = 1 / (c dt), the solver finds the impulse -c dt qdot(t + dt): the
// damper at the end of the step (backward Euler), stable at any step and coupled with the contacts.
#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>

namespace blaberus::sim {

class JointDampingConstraint : public btMultiBodyConstraint {
 public:
  // damping [N m s/rad] on the one-dof revolute joint of `link`.
  JointDampingConstraint(btMultiBody* body, int link, double damping);

  // Whether the world holds it (inactive: out of the world, and the damping an explicit torque).
  void set_active(bool on) { active_ = on; }
  bool active() const { return active_; }

  void finalizeMultiDof() override;
  int getIslandIdA() const override;
  int getIslandIdB() const override { return getIslandIdA(); }
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data, const btContactSolverInfo& info) override;
  void debugDraw(btIDebugDraw*) override {}

 private:
  double damping_;
  bool active_ = true;
};

}  // namespace blaberus::sim
