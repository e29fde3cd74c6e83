#include "seam/plant.h"

#include <fmt/format.h>

#include <cmath>

#include "common/errors.h"

namespace blaberus::seam {

std::string_view to_string(FaultKind k) {
  switch (k) {
    case FaultKind::WrongInterface: return "wrong-interface";
    case FaultKind::MissingCommand: return "missing-command";
    case FaultKind::OutOfRange: return "out-of-range";
    case FaultKind::NotFinite: return "not-finite";
    case FaultKind::LayoutMismatch: return "layout-mismatch";
    case FaultKind::Injected: return "injected";
    case FaultKind::Simulation: return "simulation";
    case FaultKind::Hardware: return "hardware";
  }
  return "unknown";
}

std::string Fault::str() const { return fmt::format("t={:.6g} s: {}", time.seconds, message); }

Plant::Plant(PlantInterfaces interfaces, Clock clock) : interfaces_(std::move(interfaces)), clock_(clock) {
  interfaces_.validate();
  constexpr JointSensorSet every_joint_sensor = JointSensor::Angle | JointSensor::Velocity | kLinePressures;
  constexpr FootSensorSet every_foot_sensor = FootSensor::Contact | FootSensor::Force;
  for (const auto m : interfaces_.measures) drops_readings_ = drops_readings_ || m != every_joint_sensor;
  for (const auto f : interfaces_.feet) drops_readings_ = drops_readings_ || f != every_foot_sensor;
}

void Plant::read(Sensors& out) {
  if (out.joint_count() != layout().joint_count() || out.foot_count() != layout().leg_count())
    throw RunError(fmt::format("sensors sized for {} joints and {} feet read from plant '{}' with {} and {}",
                               out.joint_count(), out.foot_count(), name(), layout().joint_count(),
                               layout().leg_count()));
  out.clear();
  out.time = clock_.stamp(now_);
  do_read(out);
  if (drops_readings_) drop_undeclared(out);
}

void Plant::drop_undeclared(Sensors& out) const {
  for (int j = 0; j < out.joint_count(); ++j) {
    const JointSensorSet has = interfaces_.measures[static_cast<std::size_t>(j)];
    auto& js = out.joint(j);
    if (!has.contains(JointSensor::Angle)) js.angle.reset();
    if (!has.contains(JointSensor::Velocity)) js.velocity.reset();
    if (!has.contains(JointSensor::FlexorPressure)) js.flexor_pressure.reset();
    if (!has.contains(JointSensor::ExtensorPressure)) js.extensor_pressure.reset();
  }
  for (int l = 0; l < out.foot_count(); ++l) {
    const FootSensorSet has = interfaces_.feet[static_cast<std::size_t>(l)];
    auto& fs = out.foot(l);
    if (!has.contains(FootSensor::Contact)) fs.contact.reset();
    if (!has.contains(FootSensor::Force)) fs.force.reset();
  }
}

void Plant::redeclare_accepts(int joint, InterfaceSet accepts) {
  if (now_ != 0) throw RunError(fmt::format("plant '{}' changed what it accepts during a run", name()));
  interfaces_.accepts.at(static_cast<std::size_t>(joint)) = accepts;
}

void Plant::write(const Commands& cmd) {
  refuse_if_faulted("write");
  if (in_safe_state_)
    throw RunError(fmt::format("plant '{}' is in its safe state; reset() it before writing commands", name()));
  if (validate(cmd)) do_write(cmd);
}

bool Plant::validate(const Commands& cmd) {
  const PlantLayout& lay = layout();
  if (cmd.joint_count() != lay.joint_count()) {
    raise_fault(FaultKind::LayoutMismatch, -1,
                fmt::format("commands for {} joints written to plant '{}' with {} joints", cmd.joint_count(), name(),
                            lay.joint_count()));
    return false;
  }
  for (int j = 0; j < lay.joint_count(); ++j) {
    const JointCommand& c = cmd.joint(j);
    const std::string& jn = lay.joints[j].name;
    if (!c.mode) {
      raise_fault(FaultKind::MissingCommand, j, fmt::format("no command for joint {} (plant '{}')", jn, name()));
      return false;
    }
    if (!accepts(j).contains(*c.mode)) {
      raise_fault(FaultKind::WrongInterface, j,
                  fmt::format("plant '{}' accepts only {} on joint {} but was sent {}", name(), accepts(j).str(), jn,
                              to_string(*c.mode)));
      return false;
    }
    switch (*c.mode) {
      case CommandInterface::Position:
      case CommandInterface::Torque: {
        const bool pos = *c.mode == CommandInterface::Position;
        const double v = pos ? c.position : c.torque;
        if (!std::isfinite(v)) {
          raise_fault(FaultKind::NotFinite, j,
                      fmt::format("{} for joint {} is {}", pos ? "position target" : "torque", jn, v));
          return false;
        }
        break;
      }
      case CommandInterface::ValveDuty:
        for (int k = 0; k < kValvesPerJoint; ++k) {
          const double d = c.duty[k];
          if (std::isfinite(d) && d >= 0.0 && d <= 1.0) continue;
          const std::string vn = lay.valve_name(j * kValvesPerJoint + k);
          if (!std::isfinite(d))
            raise_fault(FaultKind::NotFinite, j, fmt::format("valve duty for {} is {}", vn, d));
          else
            raise_fault(FaultKind::OutOfRange, j, fmt::format("valve duty {} for {} is outside [0, 1]", d, vn));
          return false;
        }
        break;
    }
  }
  return true;
}

void Plant::advance(Ticks n) {
  refuse_if_faulted("advance");
  if (n < 0) throw RunError(fmt::format("plant '{}' asked to advance by {} ticks", name(), n));
  if (n == 0) return;
  Ticks done = do_advance(n);
  if (done < 0) done = 0;
  if (done > n) done = n;
  now_ += done;
  if (done < n && !faulted())
    raise_fault(FaultKind::Simulation, -1,
                fmt::format("plant '{}' stopped after {} of {} ticks without a reason", name(), done, n));
}

void Plant::safe_state() {
  do_safe_state(safe_mode_);
  in_safe_state_ = true;
}

void Plant::reset() {
  faults_.clear();
  in_safe_state_ = false;
  now_ = 0;
  do_reset();
}

void Plant::raise_fault(FaultKind kind, int joint, std::string message) {
  raise_fault_at(now_, kind, joint, std::move(message));
}

void Plant::raise_fault_at(Ticks at, FaultKind kind, int joint, std::string message) {
  faults_.push_back(Fault{clock_.stamp(at), joint, kind, std::move(message)});
  if (listener_) listener_(faults_.back());
}

void Plant::refuse_if_faulted(std::string_view call) const {
  if (faulted())
    throw RunError(fmt::format("plant '{}' refuses {}() in a fault state ({}); reset() it first", name(), call,
                               faults_.front().message));
}

}  // namespace blaberus::seam
