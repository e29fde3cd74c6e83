#pragma once
// What a plant is made of, as far as the control seam cares: legs, joints and the valves that
// drive them. The model fills this in at compile time; every Commands/Sensors array is sized
// from it, so a design variant with fewer joints needs no other change (never a constant 24/96).
#include <string>
#include <string_view>
#include <vector>

namespace blaberus::model {
struct Model;
}

namespace blaberus::seam {

// Each joint is driven by an antagonistic pair of air muscles; each muscle has an inlet
// (supply) and an outlet (exhaust) valve.
enum class Muscle : int { Flexor = 0, Extensor = 1 };
enum class Valve : int { Inlet = 0, Outlet = 1 };

inline constexpr int kMusclesPerJoint = 2;
inline constexpr int kValvesPerMuscle = 2;
inline constexpr int kValvesPerJoint = kMusclesPerJoint * kValvesPerMuscle;

// Valve order is joint-major, then flexor/extensor, then inlet/outlet: this is the order of
// Commands duties, recorder columns and hardware channel maps, so it is fixed here once.
constexpr int valve_index(int joint, Muscle m, Valve v) {
  return joint * kValvesPerJoint + static_cast<int>(m) * kValvesPerMuscle + static_cast<int>(v);
}

struct ValveRef {
  int joint = 0;
  Muscle muscle = Muscle::Flexor;
  Valve valve = Valve::Inlet;
};

constexpr ValveRef valve_ref(int index) {
  return ValveRef{index / kValvesPerJoint,
                  static_cast<Muscle>((index % kValvesPerJoint) / kValvesPerMuscle),
                  static_cast<Valve>(index % kValvesPerMuscle)};
}

std::string_view to_string(Muscle m);  // "flexor" | "extensor"
std::string_view to_string(Valve v);   // "inlet" | "outlet"

struct LegSlot {
  std::string name;  // "RF"; the foot of the leg carries the same name
};

struct JointSlot {
  std::string name;    // "RF.alpha": unique, used in every message and signal name
  int leg_index = -1;  // into PlantLayout::legs
};

struct PlantLayout {
  std::vector<LegSlot> legs;
  std::vector<JointSlot> joints;

  int joint_count() const { return static_cast<int>(joints.size()); }
  int leg_count() const { return static_cast<int>(legs.size()); }
  int valve_count() const { return joint_count() * kValvesPerJoint; }

  // Checked versions: throw std::out_of_range for a joint/valve not in this layout.
  int valve(int joint, Muscle m, Valve v) const;
  std::string valve_name(int index) const;  // "RF.alpha.flexor.inlet"
  const std::string& joint_name(int joint) const;

  int find_joint(std::string_view name) const;  // -1 when absent
  int find_leg(std::string_view name) const;    // -1 when absent

  // Throws InputError for duplicate or empty names and joints pointing at no leg.
  void validate() const;
};

// A layout from legs and, per leg, its joint names ("alpha" -> "RF.alpha"). Validated.
struct LegSpec {
  std::string name;
  std::vector<std::string> joints;
};
PlantLayout make_layout(const std::vector<LegSpec>& legs);

// The plant layout of a compiled model: its legs and joints in canonical order ("RF.alpha").
// Every backend is sized from it.
PlantLayout layout_of(const model::Model& model);

}  // namespace blaberus::seam
