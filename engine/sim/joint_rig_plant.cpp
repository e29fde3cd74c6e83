#include "sim/joint_rig_plant.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "common/errors.h"

namespace blaberus::sim {
JointRigPlant::JointRigPlant(const pneumatics::PneumaticModel& pm, seam::PlantLayout robot, JointRigOptions options)
    : Plant(seam::PlantInterfaces::uniform("joint test stand", std::move(robot), seam::CommandInterface::ValveDuty,
                                           seam::JointSensor::Angle | seam::kLinePressures, {}),  // no velocity: as Robot V
            seam::Clock::from_period(options.pneumatic.substep)),
      pm_(pm),
      o_(std::move(options)) {
  const auto nj = static_cast<std::size_t>(pm.joint_count());
  if (layout().joint_count() != pm.joint_count())
    throw InputError(fmt::format("joint test stand: the pneumatics drive {} joints, the layout has {}", nj, layout().joint_count()));
  if (o_.joint < -1 || o_.joint >= pm.joint_count()) throw InputError(fmt::format("joint test stand: no joint {} (-1: every joint clamped)", o_.joint));
  if (o_.initial_q.size() != nj) throw InputError(fmt::format("joint test stand: {} initial angles for {} joints", o_.initial_q.size(), nj));
  if (!o_.initial_gauge.empty() && o_.initial_gauge.size() != static_cast<std::size_t>(pm.line_count()))
    throw InputError("joint test stand: initial pressures are not one per pressure line");
  if (!(o_.inertia > 0) || !(o_.pneumatic.substep > 0)) throw InputError("joint test stand: inertia and substep must be positive");
  tau_.assign(nj, 0.0);
  duties_.assign(nj * seam::kValvesPerJoint, 0.0);
  do_reset();
}

void JointRigPlant::do_reset() {
  q_ = o_.initial_q;
  qdot_.assign(q_.size(), 0.0);
  s_ = pneumatics::initial_state(pm_, q_, o_.initial_gauge);
}

double JointRigPlant::angle() const { return o_.joint < 0 ? NAN : q_[static_cast<std::size_t>(o_.joint)]; }

double JointRigPlant::pneumatic_torque() {
  if (o_.joint < 0) return NAN;
  pneumatics::joint_torques(pm_, s_, q_, tau_);
  return tau_[static_cast<std::size_t>(o_.joint)];
}

void JointRigPlant::do_read(seam::Sensors& out) {
  for (int j = 0; j < out.joint_count(); ++j) {
    const auto jj = static_cast<std::size_t>(j);
    auto& js = out.joint(j);
    js.angle = q_[jj];
    js.flexor_pressure = s_.lines[2 * jj].pressure;
    js.extensor_pressure = s_.lines[2 * jj + 1].pressure;
  }
}

void JointRigPlant::do_write(const seam::Commands& cmd) {
  for (int j = 0; j < cmd.joint_count(); ++j)
    std::copy(cmd.joint(j).duty.begin(), cmd.joint(j).duty.end(), duties_.begin() + static_cast<std::ptrdiff_t>(seam::kValvesPerJoint * j));
  pneumatics::set_duties(pm_, s_, duties_);
}

seam::Ticks JointRigPlant::do_advance(seam::Ticks n) {
  const double dt = o_.pneumatic.substep;
  if (o_.joint < 0) {  // every joint clamped: only the air moves
    for (seam::Ticks k = 0; k < n; ++k) pneumatics::advance(pm_, o_.pneumatic, s_, q_, qdot_, dt, tau_);
    return n;
  }
  const auto j = static_cast<std::size_t>(o_.joint);
  const double lo = pm_.joints[j].rom_min, hi = pm_.joints[j].rom_max;
  // Only the free joint moves (the others' rates stay 0), so qdot_ is the joints' motion.
  for (seam::Ticks k = 0; k < n; ++k) {
    pneumatics::advance(pm_, o_.pneumatic, s_, q_, qdot_, dt, tau_);
    const double acc = (tau_[j] + o_.load - o_.damping * qdot_[j]) / o_.inertia;
    qdot_[j] += acc * dt;
    q_[j] += qdot_[j] * dt;
    if (q_[j] < lo || q_[j] > hi) {  // the joint's mechanical stops
      q_[j] = std::clamp(q_[j], lo, hi);
      qdot_[j] = 0.0;
    }
  }
  return n;
}

void JointRigPlant::do_safe_state(seam::SafeStateMode mode) {
  for (std::size_t l = 0; l < s_.lines.size(); ++l) {
    duties_[2 * l] = 0.0;
    duties_[2 * l + 1] = mode == seam::SafeStateMode::Vent ? 1.0 : 0.0;
  }
  pneumatics::set_duties(pm_, s_, duties_);
}

}  // namespace blaberus::sim
