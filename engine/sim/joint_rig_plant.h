#pragma once
// One joint of the robot on a test stand (seed 8.5.3, figures 83-84): the robot's whole pneumatic
// model, every line integrated, with one joint free on its own inertia, viscous damping, a constant
// load and its range of motion as hard stops, and every other joint clamped where it starts. With
// `joint = -1` no joint is free: every joint is clamped where it starts, so every line is a
// blocked chamber (what a pressure loop is measured on, the pressure_step task). It accepts valve
// duties on every joint and measures every joint's angle and both line pressures, as the robot's
// sensors would.
//
// One base tick is one pneumatic substep; physics time is ticks x substep exactly as configured.
#include <vector>

#include "pneumatics/pneumatic_model.h"
#include "pneumatics/system.h"
#include "seam/plant.h"

namespace blaberus::sim {

struct JointRigOptions {
  int joint = 0;                       // the free joint (model order); -1: none, every joint clamped
  double inertia = 4e-3;               // about its axis [kg m^2]
  double damping = 0.4;                // [N m s/rad]
  double load = 0;                     // constant torque on it [N m]
  std::vector<double> initial_q;       // every joint [rad]; the others stay there
  std::vector<double> initial_gauge;   // per line [Pa]; empty: atmospheric
  pneumatics::PneumaticOptions pneumatic;  // valve model; pneumatic.substep is the base tick
};

class JointRigPlant : public seam::Plant {
 public:
  // `pm` outlives the plant; `layout` is the robot's (seam::layout_of). Throws InputError for a
  // joint or initial state that does not fit them.
  JointRigPlant(const pneumatics::PneumaticModel& pm, seam::PlantLayout robot, JointRigOptions options);

  // Ground truth at the current state: the free joint's angle and the muscles' torque on it (NaN
  // for both when every joint is clamped).
  double angle() const;
  double pneumatic_torque();  // [N m], eq. 44 at the current pressures and angles
  const pneumatics::PneumaticState& pneumatic_state() const { return s_; }
  double seconds_at(seam::Ticks t) const { return static_cast<double>(t) * o_.pneumatic.substep; }

 protected:
  void do_read(seam::Sensors& out) override;
  void do_write(const seam::Commands& cmd) override;
  seam::Ticks do_advance(seam::Ticks n) override;
  void do_safe_state(seam::SafeStateMode mode) override;
  void do_reset() override;

 private:
  const pneumatics::PneumaticModel& pm_;
  JointRigOptions o_;
  pneumatics::PneumaticState s_;
  std::vector<double> q_, qdot_, tau_, duties_;
};

}  // namespace blaberus::sim
