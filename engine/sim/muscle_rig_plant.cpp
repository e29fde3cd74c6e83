#include "sim/muscle_rig_plant.h"

#include <fmt/format.h>

#include "common/errors.h"

namespace blaberus::sim {
namespace {

seam::PlantInterfaces rig_interfaces() {
  return seam::PlantInterfaces::uniform("actuator test rig", seam::make_layout({{"rig", {"muscle"}}}), seam::CommandInterface::ValveDuty,
                                        seam::JointSensor::FlexorPressure, {});
}

}  // namespace

MuscleRigPlant::MuscleRigPlant(MuscleRigOptions options) : Plant(rig_interfaces(), seam::Clock::from_period(options.substep)), o_(std::move(options)) {
  if (!(o_.rest_length > 0) || !(o_.load > 0) || !(o_.substep > 0))
    throw InputError(fmt::format("actuator test rig: rest length {} m, load {} kg and substep {} s must be positive", o_.rest_length, o_.load,
                                 o_.substep));
  volume_ = pneumatics::volume_curve(o_.muscle, o_.force_model);
  do_reset();
}

void MuscleRigPlant::do_reset() {
  const auto& m = o_.muscle;
  // At rest the unpressurised muscle carries the mass on its stretch end stop.
  h_ = m.stretch_stiffness > 0 ? -m.max_stretch - o_.load * o_.gravity / m.stretch_stiffness : -m.max_stretch;
  l_ = o_.rest_length * (1 - h_);
  ldot_ = 0;
  chamber_ = pneumatics::Chamber{o_.gas.atmosphere, 0, pneumatics::muscle_volume(m, volume_, o_.rest_length, h_) + m.fitting_volume};
  chamber_.m = chamber_.p * chamber_.v / (pneumatics::kGasConstantAir * o_.gas.temperature);
  valve_[0] = valve_[1] = pneumatics::ValveState{};
  duty_[0] = duty_[1] = 0;
  conflicts_ = 0;
}

void MuscleRigPlant::do_read(seam::Sensors& out) { out.joint(0).flexor_pressure = chamber_.p; }

void MuscleRigPlant::do_write(const seam::Commands& cmd) {
  const auto& d = cmd.joint(0).duty;
  const int ext_in = seam::valve_index(0, seam::Muscle::Extensor, seam::Valve::Inlet);
  if (d[static_cast<std::size_t>(ext_in)] != 0.0 || d[static_cast<std::size_t>(ext_in + 1)] != 0.0) {
    raise_fault(seam::FaultKind::OutOfRange, 0, "the actuator test rig has one muscle (the flexor line); its extensor valve duties must be 0");
    return;
  }
  const double in = d[0], out = d[1];
  // The interlock, as on every line of the robot: inlet and outlet together keep both closed.
  if (in > 0.0 && out > 0.0) {
    ++conflicts_;
    duty_[0] = duty_[1] = 0.0;
  } else {
    duty_[0] = in;
    duty_[1] = out;
  }
}

seam::Ticks MuscleRigPlant::do_advance(seam::Ticks n) {
  const double dt = o_.substep, M = o_.load, c = o_.damping, l0 = o_.rest_length;
  for (seam::Ticks k = 0; k < n; ++k) {
    const double t = seconds_at(now() + k);
    for (int v = 0; v < 2; ++v) pneumatics::update_valve(valve_[v], pneumatics::pwm_command(duty_[v], o_.timing.period, t), t, o_.timing);
    const double v_new = pneumatics::muscle_volume(o_.muscle, volume_, l0, h_) + o_.muscle.fitting_volume;
    (void)pneumatics::step_chamber(chamber_, v_new, {valve_[0].open ? 1.0 : 0.0, valve_[1].open ? 1.0 : 0.0}, o_.supply_absolute, o_.gas, dt);
    const double f = pneumatics::muscle_force(o_.muscle, o_.force_model, chamber_.p - o_.gas.atmosphere, h_);
    // The mass hangs below: the length grows with gravity and shrinks with tension.
    const double lddot = o_.gravity - f / M - c / M * ldot_;
    ldot_ += lddot * dt;
    l_ += ldot_ * dt;
    h_ = (l0 - l_) / l0;
  }
  return n;
}

void MuscleRigPlant::do_safe_state(seam::SafeStateMode mode) {
  duty_[0] = 0.0;
  duty_[1] = mode == seam::SafeStateMode::Vent ? 1.0 : 0.0;
}

}  // namespace blaberus::sim
