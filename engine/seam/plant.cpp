#include "sim/plant.h"

#include <fmt/format.h>

#include <cmath>

#include "common/errors.h"

namespace blaberus::sim {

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

Plant::Plant(std::string name, PlantLayout layout, Clock clock)
    : name_(std::move(name)), layout_(std::move(layout)), clock_(clock) {
  layout_.validate();
}

void Plant::read(Sensors& out) {
  if (out.joint_count() != layout_.joint_count() || out.foot_count() != layout_.leg_count())
    throw RunError(fmt::format("sensors sized for {} joints and {} feet read from plant '{}' with {} and {}",
                               out.joint_count(), out.foot_count(), name_, layout_.joint_count(),
                               layout_.leg_count()));
  out.clear();
  out.time = clock_.stamp(now_);
  do_read(out);
}

void Plant::write(const Commands& cmd) {
  refuse_if_faulted("write");
  if (in_safe_state_)
    throw RunError(fmt::format("plant '{}' is in its safe state; reset() it before writing commands", name_));
  if (validate(cmd)) do_write(cmd);
}

bool Plant::validate(const Commands& cmd) {
  if (cmd.joint_count() != layout_.joint_count()) {
    raise_fault(FaultKind::LayoutMismatch, -1,
                fmt::format("commands for {} joints written to plant '{}' with {} joints", cmd.joint_count(), name_,
                            layout_.joint_count()));
    return false;
  }
  for (int j = 0; j < layout_.joint_count(); ++j) {
    const JointCommand& c = cmd.joint(j);
    const std::string& jn = layout_.joints[j].name;
    if (!c.mode) {
      raise_fault(FaultKind::MissingCommand, j, fmt::format("no command for joint {} (plant '{}')", jn, name_));
      return false;
    }
    if (!accepts(j).contains(*c.mode)) {
      raise_fault(FaultKind::WrongInterface, j,
                  fmt::format("plant '{}' accepts only {} on joint {} but was sent {}", name_, accepts(j).str(), jn,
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
          const std::string vn = layout_.valve_name(j * kValvesPerJoint + k);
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
  if (n < 0) throw RunError(fmt::format("plant '{}' asked to advance by {} ticks", name_, n));
  if (n == 0) return;
  Ticks done = do_advance(n);
  if (done < 0) done = 0;
  if (done > n) done = n;
  now_ += done;
  if (done < n && !faulted())
    raise_fault(FaultKind::Simulation, -1,
                fmt::format("plant '{}' stopped after {} of {} ticks without a reason", name_, done, n));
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
    throw RunError(fmt::format("plant '{}' refuses {}() in a fault state ({}); reset() it first", name_, call,
                               faults_.front().message));
}

ControllerNeeds ControllerNeeds::uniform(std::string name, const PlantLayout& layout, InterfaceSet produces) {
  return ControllerNeeds{std::move(name), std::vector<InterfaceSet>(layout.joints.size(), produces)};
}

void check_compatible(const ControllerNeeds& controller, const Plant& plant) {
  const PlantLayout& layout = plant.layout();
  if (static_cast<int>(controller.joints.size()) != layout.joint_count())
    throw InputError(fmt::format("controller '{}' drives {} joints but plant '{}' has {}", controller.name,
                                 controller.joints.size(), plant.name(), layout.joint_count()));
  int first = -1, bad = 0;
  for (int j = 0; j < layout.joint_count(); ++j) {
    if ((controller.joints[j] & plant.accepts(j)).empty()) {
      if (first < 0) first = j;
      ++bad;
    }
  }
  if (first < 0) return;
  const InterfaceSet wants = controller.joints[first], has = plant.accepts(first);
  std::string msg =
      wants.empty()
          ? fmt::format("controller '{}' sends no commands to joint {}", controller.name, layout.joints[first].name)
          : fmt::format("controller '{}' commands {} but plant '{}' {} on joint {}", controller.name, wants.str(),
                        plant.name(), has.empty() ? "accepts no commands" : "accepts only " + has.str(),
                        layout.joints[first].name);
  if (bad > 1) msg += fmt::format(" (and {} more joint{})", bad - 1, bad > 2 ? "s" : "");
  throw InputError(msg);
}

}  // namespace blaberus::sim
