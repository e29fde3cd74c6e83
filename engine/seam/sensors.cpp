#include "seam/sensors.h"

namespace blaberus::seam {

Sensors::Sensors(const PlantLayout& layout) : joints_(layout.joints.size()), feet_(layout.legs.size()) {}

void Sensors::clear() {
  time = Timestamp{};
  for (auto& j : joints_) j = JointSensors{};
  for (auto& f : feet_) f = FootSensors{};
}

}  // namespace blaberus::seam
