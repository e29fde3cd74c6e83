#pragma once
// What a plant reports back each control tick: only what a real robot could measure. Ground
// truth a simulator knows (body pose, true contact forces, chamber temperatures) does not belong
// here; it goes to the recorder, so a controller tested in simulation cannot cheat.
//
// Every field is a std::optional. Which sensors a plant has is declared up front
// (PlantInterfaces::measures: a kinematic plant has no pressures, the real robot has no velocity
// sensors) and Plant::read drops anything undeclared; a declared reading that is absent on one
// tick is a dropout (a broken line, a lost frame). optional<double> lives inline in a vector
// allocated once from the layout, so reading and clearing are allocation-free per tick.
#include <optional>
#include <span>
#include <vector>

#include "seam/clock.h"
#include "seam/plant_layout.h"

namespace blaberus::seam {

struct JointSensors {
  std::optional<double> angle;              // [rad], model joint convention
  std::optional<double> velocity;           // [rad/s]
  std::optional<double> flexor_pressure;    // [Pa], absolute
  std::optional<double> extensor_pressure;  // [Pa], absolute

  std::optional<double>& pressure(Muscle m) { return m == Muscle::Flexor ? flexor_pressure : extensor_pressure; }
  const std::optional<double>& pressure(Muscle m) const {
    return m == Muscle::Flexor ? flexor_pressure : extensor_pressure;
  }
};

// One foot per leg, indexed like PlantLayout::legs.
struct FootSensors {
  std::optional<bool> contact;  // touching the ground
  std::optional<double> force;  // normal load on the foot [N], as a foot load cell measures
};

class Sensors {
 public:
  explicit Sensors(const PlantLayout& layout);

  Timestamp time;  // when the reading was taken, in plant time

  int joint_count() const { return static_cast<int>(joints_.size()); }
  int foot_count() const { return static_cast<int>(feet_.size()); }
  JointSensors& joint(int j) { return joints_.at(j); }
  const JointSensors& joint(int j) const { return joints_.at(j); }
  FootSensors& foot(int leg) { return feet_.at(leg); }
  const FootSensors& foot(int leg) const { return feet_.at(leg); }
  std::span<JointSensors> joints() { return joints_; }
  std::span<const JointSensors> joints() const { return joints_; }
  std::span<FootSensors> feet() { return feet_; }
  std::span<const FootSensors> feet() const { return feet_; }

  void clear();  // every field absent, time zero; sizes kept

 private:
  std::vector<JointSensors> joints_;
  std::vector<FootSensors> feet_;
};

}  // namespace blaberus::seam
