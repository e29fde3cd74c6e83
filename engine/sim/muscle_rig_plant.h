#pragma once
// The seed's actuator test rig (5.2.2) as a plant: one air muscle hangs from a frame with a mass
// on its end, filled through its inlet valve from an ideal regulator and vented through its
// outlet. The layout has one joint, "rig.muscle", whose flexor line is the muscle (the rig has no
// extensor: its duties must stay 0). It accepts valve duties and measures the line pressure; the
// load's position is ground truth (length(), contraction()), not a sensor.
//
// One base tick is one substep; physics time is ticks x substep exactly as configured, so the
// valves' delays land on the same substeps whatever the clock rounds its rate to.
#include "pneumatics/force_model.h"
#include "pneumatics/system.h"
#include "pneumatics/valve.h"
#include "seam/plant.h"

namespace blaberus::sim {

struct MuscleRigOptions {
  pneumatics::MuscleType muscle;
  double rest_length = 0.3;   // [m]
  dsl::ForceModelKind force_model = dsl::ForceModelKind::Sarosi;
  pneumatics::ChamberGas gas;
  pneumatics::ValveTiming timing;
  double supply_absolute = 0; // [Pa] the regulator
  double load = 0;            // hanging mass [kg]
  double damping = 0;         // viscous losses of muscle and rig [kg/s]
  double gravity = 9.80665;   // [m/s^2]
  double substep = 1e-4;      // [s], one base tick
};

class MuscleRigPlant : public seam::Plant {
 public:
  // Throws InputError for a non-positive rest length, load or substep.
  explicit MuscleRigPlant(MuscleRigOptions options);

  double length() const { return l_; }         // [m]
  double contraction() const { return h_; }    // (l0 - l) / l0
  double gauge_pressure() const { return chamber_.p - o_.gas.atmosphere; }  // [Pa]
  double seconds_at(seam::Ticks t) const { return static_cast<double>(t) * o_.substep; }  // physics time
  std::uint64_t interlock_conflicts() const { return conflicts_; }

 protected:
  void do_read(seam::Sensors& out) override;
  void do_write(const seam::Commands& cmd) override;
  seam::Ticks do_advance(seam::Ticks n) override;
  void do_safe_state(seam::SafeStateMode mode) override;
  void do_reset() override;

 private:
  MuscleRigOptions o_;
  pneumatics::VolumeCurve volume_;  // the muscle's breakpoints, found once
  double duty_[2] = {0, 0};  // inlet, outlet after the interlock
  pneumatics::Chamber chamber_;
  pneumatics::ValveState valve_[2];
  double h_ = 0, l_ = 0, ldot_ = 0;
  std::uint64_t conflicts_ = 0;
};

}  // namespace blaberus::sim
