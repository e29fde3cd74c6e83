#pragma once
// What the controller tells the plant each control tick. Per joint it chooses one command
// interface; the plant states which interfaces it accepts (Plant::accepts) and check_compatible
// refuses a mismatch before a run starts. Allocated once from the layout and reused every tick.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "seam/plant_layout.h"

namespace blaberus::seam {

enum class CommandInterface : std::uint8_t {
  Position = 1,   // joint angle target [rad]; the plant tracks it (kinematic plant)
  Torque = 2,     // joint torque [N m]
  ValveDuty = 4,  // four PWM duty cycles in [0, 1] (Bullet plant, real robot)
};

// Plural noun for messages: "position targets", "torques", "valve duties".
std::string_view to_string(CommandInterface i);

// A set of interfaces as a bitmask: what a plant accepts or what a controller can produce.
class InterfaceSet {
 public:
  constexpr InterfaceSet() = default;
  constexpr InterfaceSet(CommandInterface i) : bits_(static_cast<std::uint8_t>(i)) {}  // NOLINT: implicit
  static constexpr InterfaceSet all() { return from_bits(7); }

  constexpr bool contains(CommandInterface i) const { return (bits_ & static_cast<std::uint8_t>(i)) != 0; }
  constexpr bool empty() const { return bits_ == 0; }
  constexpr std::uint8_t bits() const { return bits_; }
  constexpr InterfaceSet operator|(InterfaceSet o) const { return from_bits(bits_ | o.bits_); }
  constexpr InterfaceSet operator&(InterfaceSet o) const { return from_bits(bits_ & o.bits_); }
  constexpr bool operator==(const InterfaceSet&) const = default;

  std::string str() const;  // "position targets or torques"; "nothing" when empty

 private:
  static constexpr InterfaceSet from_bits(unsigned b) {
    InterfaceSet s;
    s.bits_ = static_cast<std::uint8_t>(b & 7u);
    return s;
  }
  std::uint8_t bits_ = 0;
};

constexpr InterfaceSet operator|(CommandInterface a, CommandInterface b) {
  return InterfaceSet(a) | InterfaceSet(b);
}

struct JointCommand {
  // Empty until the controller first commands the joint; a plant refuses to run with an
  // uncommanded joint rather than guess what the controller meant.
  std::optional<CommandInterface> mode;
  double position = 0.0;  // [rad], model joint convention
  double torque = 0.0;    // [N m]
  // In valve order: flexor inlet, flexor outlet, extensor inlet, extensor outlet; each in [0, 1].
  std::array<double, kValvesPerJoint> duty{};
};

class Commands {
 public:
  explicit Commands(const PlantLayout& layout);

  int joint_count() const { return static_cast<int>(joints_.size()); }
  int valve_count() const { return joint_count() * kValvesPerJoint; }
  const JointCommand& joint(int j) const { return joints_.at(j); }
  std::span<const JointCommand> joints() const { return joints_; }

  // Setters choose the interface for the joint and store the value; values persist across
  // ticks until overwritten. Range checks happen in Plant::write, where a fault can be raised.
  void set_position(int j, double rad);
  void set_torque(int j, double newton_metres);
  void set_duty(int j, Muscle m, Valve v, double duty);
  void set_duties(int j, const std::array<double, kValvesPerJoint>& duties);

  double duty(int valve) const;  // by flat valve index, see valve_index()
  void clear();                  // every joint back to "not commanded", values zeroed

 private:
  std::vector<JointCommand> joints_;
};

}  // namespace blaberus::seam
