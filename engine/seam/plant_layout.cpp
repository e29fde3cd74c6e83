#include "seam/plant_layout.h"

#include <fmt/format.h>

#include <set>
#include <stdexcept>

#include "common/errors.h"
#include "model/model.h"

namespace blaberus::seam {

std::string_view to_string(Muscle m) { return m == Muscle::Flexor ? "flexor" : "extensor"; }
std::string_view to_string(Valve v) { return v == Valve::Inlet ? "inlet" : "outlet"; }

int PlantLayout::valve(int joint, Muscle m, Valve v) const {
  if (joint < 0 || joint >= joint_count())
    throw std::out_of_range(fmt::format("joint {} not in a layout of {} joints", joint, joint_count()));
  return valve_index(joint, m, v);
}

std::string PlantLayout::valve_name(int index) const {
  if (index < 0 || index >= valve_count())
    throw std::out_of_range(fmt::format("valve {} not in a layout of {} valves", index, valve_count()));
  const ValveRef r = valve_ref(index);
  return fmt::format("{}.{}.{}", joints[r.joint].name, to_string(r.muscle), to_string(r.valve));
}

const std::string& PlantLayout::joint_name(int joint) const { return joints.at(joint).name; }

int PlantLayout::find_joint(std::string_view name) const {
  for (int j = 0; j < joint_count(); ++j)
    if (joints[j].name == name) return j;
  return -1;
}

int PlantLayout::find_leg(std::string_view name) const {
  for (int l = 0; l < leg_count(); ++l)
    if (legs[l].name == name) return l;
  return -1;
}

void PlantLayout::validate() const {
  std::set<std::string_view> seen;
  for (const auto& l : legs) {
    if (l.name.empty()) throw InputError("plant layout: a leg has an empty name");
    if (!seen.insert(l.name).second) throw InputError(fmt::format("plant layout: leg '{}' appears twice", l.name));
  }
  seen.clear();
  for (const auto& j : joints) {
    if (j.name.empty()) throw InputError("plant layout: a joint has an empty name");
    if (!seen.insert(j.name).second)
      throw InputError(fmt::format("plant layout: joint '{}' appears twice", j.name));
    if (j.leg_index < 0 || j.leg_index >= leg_count())
      throw InputError(fmt::format("plant layout: joint '{}' refers to leg {} but there are {} legs", j.name,
                                   j.leg_index, leg_count()));
  }
}

PlantLayout make_layout(const std::vector<LegSpec>& legs) {
  PlantLayout out;
  for (const auto& leg : legs) {
    const int li = out.leg_count();
    out.legs.push_back(LegSlot{leg.name});
    for (const auto& j : leg.joints) out.joints.push_back(JointSlot{leg.name + "." + j, li});
  }
  out.validate();
  return out;
}

PlantLayout layout_of(const model::Model& model) {
  std::vector<LegSpec> legs;
  for (const auto& l : model.legs) legs.push_back(LegSpec{l.name, l.joints});
  return make_layout(legs);
}

}  // namespace blaberus::seam
