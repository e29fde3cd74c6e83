#pragma once
// What a plant declares before it is opened, and what a controller needs from one: per joint the
// command interfaces it accepts and the sensors it has, per foot what it measures. The
// declaration is constant over a run; check_compatible compares it with a controller's needs
// before any plant exists, so the real robot's boards are never opened for a controller that
// cannot drive them.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "seam/commands.h"
#include "seam/plant_layout.h"

namespace blaberus::seam {

// What a plant measures on one joint. Line pressures are per muscle of the pair (the robot's
// pressure transducers sit on the lines, one per muscle).
enum class JointSensor : std::uint8_t {
  Angle = 1,             // [rad]
  Velocity = 2,          // [rad/s]
  FlexorPressure = 4,    // [Pa, absolute]
  ExtensorPressure = 8,  // [Pa, absolute]
};
std::string_view to_string(JointSensor s);  // "angle", "velocity", "flexor line pressure", ...

enum class FootSensor : std::uint8_t {
  Contact = 1,  // touching the ground
  Force = 2,    // normal load [N]
};
std::string_view to_string(FootSensor s);  // "contact", "load"

// A set of sensors as a bitmask.
template <class E>
class SensorSet {
 public:
  constexpr SensorSet() = default;
  constexpr SensorSet(E e) : bits_(static_cast<std::uint8_t>(e)) {}  // NOLINT: implicit
  constexpr bool contains(E e) const { return (bits_ & static_cast<std::uint8_t>(e)) != 0; }
  constexpr bool contains_all(SensorSet o) const { return (bits_ & o.bits_) == o.bits_; }
  constexpr bool empty() const { return bits_ == 0; }
  friend constexpr SensorSet operator|(SensorSet a, SensorSet b) { return from_bits(a.bits_ | b.bits_); }
  friend constexpr SensorSet operator&(SensorSet a, SensorSet b) { return from_bits(a.bits_ & b.bits_); }
  constexpr SensorSet without(SensorSet o) const { return from_bits(bits_ & ~o.bits_); }
  constexpr bool operator==(const SensorSet&) const = default;
  std::string str() const;  // "angle and velocity"; "nothing" when empty

 private:
  static constexpr SensorSet from_bits(unsigned b) {
    SensorSet s;
    s.bits_ = static_cast<std::uint8_t>(b);
    return s;
  }
  std::uint8_t bits_ = 0;
};
using JointSensorSet = SensorSet<JointSensor>;
using FootSensorSet = SensorSet<FootSensor>;
template <>
std::string SensorSet<JointSensor>::str() const;
template <>
std::string SensorSet<FootSensor>::str() const;

constexpr JointSensorSet operator|(JointSensor a, JointSensor b) { return JointSensorSet(a) | JointSensorSet(b); }
constexpr FootSensorSet operator|(FootSensor a, FootSensor b) { return FootSensorSet(a) | FootSensorSet(b); }
inline constexpr JointSensorSet kLinePressures = JointSensor::FlexorPressure | JointSensor::ExtensorPressure;

// A plant's declaration: its name, layout, and per joint and foot what it accepts and measures.
struct PlantInterfaces {
  std::string name;  // "kinematic", "bullet", "hardware"
  PlantLayout layout;
  std::vector<InterfaceSet> accepts;    // per joint
  std::vector<JointSensorSet> measures;   // per joint
  std::vector<FootSensorSet> feet;        // per leg

  // The same on every joint and foot.
  static PlantInterfaces uniform(std::string name, PlantLayout layout, InterfaceSet accepts, JointSensorSet measures,
                                 FootSensorSet feet);
  // Throws InputError when a per-joint or per-foot list does not match the layout.
  void validate() const;
};

// What a controller produces and reads, per joint and foot (indexed like the plant's layout).
struct ControllerNeeds {
  std::string name;                    // "walking controller"
  std::vector<InterfaceSet> produces;  // per joint: interfaces it can command (any one will do)
  std::vector<JointSensorSet> reads;     // per joint: sensors it cannot run without (empty: none)
  std::vector<FootSensorSet> feet;       // per leg (empty: none)
  static ControllerNeeds uniform(std::string name, const PlantLayout& layout, InterfaceSet produces, JointSensorSet reads = {});
};

// Throws InputError unless, on every joint, the plant accepts at least one interface the
// controller produces and measures every sensor it reads. The message names the first bad joint,
// e.g. "controller 'tripod+P' commands valve duties but plant 'kinematic' accepts only position
// targets on joint RF.alpha (and 23 more joints)", or "controller 'walking controller' reads
// flexor line pressure and extensor line pressure but plant 'hardware' does not measure them on
// joint RF.cf".
void check_compatible(const ControllerNeeds& controller, const PlantInterfaces& plant);

}  // namespace blaberus::seam
