#include "seam/commands.h"

#include <stdexcept>

namespace blaberus::seam {

std::string_view to_string(CommandInterface i) {
  switch (i) {
    case CommandInterface::Position: return "position targets";
    case CommandInterface::Torque: return "torques";
    case CommandInterface::ValveDuty: return "valve duties";
  }
  return "unknown commands";
}

std::string InterfaceSet::str() const {
  std::string s;
  for (auto i : {CommandInterface::Position, CommandInterface::Torque, CommandInterface::ValveDuty}) {
    if (!contains(i)) continue;
    if (!s.empty()) s += " or ";
    s += to_string(i);
  }
  return s.empty() ? "nothing" : s;
}

Commands::Commands(const PlantLayout& layout) : joints_(layout.joints.size()) {}

void Commands::set_position(int j, double rad) {
  auto& c = joints_.at(j);
  c.mode = CommandInterface::Position;
  c.position = rad;
}

void Commands::set_torque(int j, double newton_metres) {
  auto& c = joints_.at(j);
  c.mode = CommandInterface::Torque;
  c.torque = newton_metres;
}

void Commands::set_duty(int j, Muscle m, Valve v, double duty) {
  auto& c = joints_.at(j);
  c.mode = CommandInterface::ValveDuty;
  c.duty[valve_index(0, m, v)] = duty;
}

void Commands::set_duties(int j, const std::array<double, kValvesPerJoint>& duties) {
  auto& c = joints_.at(j);
  c.mode = CommandInterface::ValveDuty;
  c.duty = duties;
}

double Commands::duty(int valve) const {
  if (valve < 0) throw std::out_of_range("negative valve index");
  const ValveRef r = valve_ref(valve);
  return joints_.at(r.joint).duty[valve_index(0, r.muscle, r.valve)];
}

void Commands::clear() {
  for (auto& c : joints_) c = JointCommand{};
}

}  // namespace blaberus::seam
