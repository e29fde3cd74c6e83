#include "seam/interfaces.h"

#include <fmt/format.h>

#include <array>

#include "common/errors.h"

namespace blaberus::seam {
namespace {

constexpr std::array kJointSensors{JointSensor::Angle, JointSensor::Velocity, JointSensor::FlexorPressure, JointSensor::ExtensorPressure};
constexpr std::array kFootSensors{FootSensor::Contact, FootSensor::Force};

template <class E, std::size_t N>
std::string join_names(const SensorSet<E>& set, const std::array<E, N>& all) {
  std::vector<std::string_view> names;
  for (const E e : all)
    if (set.contains(e)) names.push_back(to_string(e));
  if (names.empty()) return "nothing";
  std::string s(names.front());
  for (std::size_t i = 1; i < names.size(); ++i) s += fmt::format("{}{}", i + 1 == names.size() ? " and " : ", ", names[i]);
  return s;
}

// "(and 23 more joints)" after the first bad joint of `bad`.
std::string more(int bad) { return bad > 1 ? fmt::format(" (and {} more joint{})", bad - 1, bad > 2 ? "s" : "") : ""; }

}  // namespace

std::string_view to_string(JointSensor s) {
  switch (s) {
    case JointSensor::Angle: return "angle";
    case JointSensor::Velocity: return "velocity";
    case JointSensor::FlexorPressure: return "flexor line pressure";
    case JointSensor::ExtensorPressure: return "extensor line pressure";
  }
  return "unknown sensor";
}

std::string_view to_string(FootSensor s) {
  switch (s) {
    case FootSensor::Contact: return "contact";
    case FootSensor::Force: return "load";
  }
  return "unknown sensor";
}

template <>
std::string SensorSet<JointSensor>::str() const {
  return join_names(*this, kJointSensors);
}
template <>
std::string SensorSet<FootSensor>::str() const {
  return join_names(*this, kFootSensors);
}

PlantInterfaces PlantInterfaces::uniform(std::string name, PlantLayout layout, InterfaceSet accepts, JointSensorSet measures,
                                         FootSensorSet feet) {
  PlantInterfaces p;
  p.name = std::move(name);
  p.accepts.assign(layout.joints.size(), accepts);
  p.measures.assign(layout.joints.size(), measures);
  p.feet.assign(layout.legs.size(), feet);
  p.layout = std::move(layout);
  return p;
}

void PlantInterfaces::validate() const {
  layout.validate();
  const auto nj = static_cast<std::size_t>(layout.joint_count()), nl = static_cast<std::size_t>(layout.leg_count());
  if (accepts.size() != nj || measures.size() != nj || feet.size() != nl)
    throw InputError(fmt::format("plant '{}' declares {} accepted interfaces, {} joint sensor sets and {} foot sensor sets "
                                 "for {} joints and {} legs",
                                 name, accepts.size(), measures.size(), feet.size(), nj, nl));
}

ControllerNeeds ControllerNeeds::uniform(std::string name, const PlantLayout& layout, InterfaceSet produces, JointSensorSet reads) {
  return ControllerNeeds{std::move(name), std::vector<InterfaceSet>(layout.joints.size(), produces),
                         std::vector<JointSensorSet>(layout.joints.size(), reads), {}};
}

void check_compatible(const ControllerNeeds& controller, const PlantInterfaces& plant) {
  const PlantLayout& layout = plant.layout;
  const auto nj = static_cast<std::size_t>(layout.joint_count());
  if (controller.produces.size() != nj || (!controller.reads.empty() && controller.reads.size() != nj))
    throw InputError(fmt::format("controller '{}' drives {} joints but plant '{}' has {}", controller.name,
                                 controller.produces.size(), plant.name, nj));
  if (!controller.feet.empty() && controller.feet.size() != plant.feet.size())
    throw InputError(fmt::format("controller '{}' reads {} feet but plant '{}' has {}", controller.name, controller.feet.size(),
                                 plant.name, plant.feet.size()));

  // Commands first: a controller that cannot drive a joint is the bigger mistake.
  int first = -1, bad = 0;
  for (std::size_t j = 0; j < nj; ++j)
    if ((controller.produces[j] & plant.accepts[j]).empty()) {
      if (first < 0) first = static_cast<int>(j);
      ++bad;
    }
  if (first >= 0) {
    const InterfaceSet wants = controller.produces[static_cast<std::size_t>(first)], has = plant.accepts[static_cast<std::size_t>(first)];
    const std::string& jn = layout.joint_name(first);
    throw InputError(
        (wants.empty() ? fmt::format("controller '{}' sends no commands to joint {}", controller.name, jn)
                       : fmt::format("controller '{}' commands {} but plant '{}' {} on joint {}", controller.name, wants.str(),
                                     plant.name, has.empty() ? "accepts no commands" : "accepts only " + has.str(), jn)) +
        more(bad));
  }
  for (std::size_t j = 0; j < controller.reads.size(); ++j) {
    const JointSensorSet missing = controller.reads[j].without(plant.measures[j]);
    if (missing.empty()) continue;
    int count = 0;
    for (std::size_t k = j; k < nj; ++k)
      if (!controller.reads[k].without(plant.measures[k]).empty()) ++count;
    throw InputError(fmt::format("controller '{}' reads {} but plant '{}' does not measure {} on joint {}", controller.name,
                                 controller.reads[j].str(), plant.name, missing.str(), layout.joint_name(static_cast<int>(j))) +
                     more(count));
  }
  for (std::size_t l = 0; l < controller.feet.size(); ++l) {
    const FootSensorSet missing = controller.feet[l].without(plant.feet[l]);
    if (!missing.empty())
      throw InputError(fmt::format("controller '{}' reads foot {} but plant '{}' does not measure it on leg {}", controller.name,
                                   missing.str(), plant.name, layout.legs[l].name));
  }
}

}  // namespace blaberus::seam
