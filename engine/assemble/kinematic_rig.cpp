// The kinematic backend: the kinematic plant (ideal or lagged position tracking, gait.plant) at
// the control rate. It has no world: no ground, no body pose, no air, so it publishes no ground
// truth; the body stays where it is, at the origin.
#include <cmath>

#include "assemble/backend.h"
#include "common/errors.h"
#include "sim/kinematic_plant.h"

namespace blaberus::assemble {
namespace {

class KinematicRig final : public PlantRig {
 public:
  KinematicRig(seam::PlantLayout layout, seam::Clock clock, sim::KinematicPlantOptions o) : plant_(std::move(layout), clock, std::move(o)) {}
  seam::Plant& plant() override { return plant_; }
  const char* label() const override { return "kinematic"; }
  void add_signals(record::SignalRegistry&, int) override {}
  void set_signals(record::SignalRegistry&) const override {}
  bool body_in_world() const override { return false; }
  bool feet_meet_ground() const override { return false; }

 private:
  sim::KinematicPlant plant_;
};

seam::Clock control_clock(const dsl::LoadedScenario& loaded) { return seam::Clock::from_hz(loaded.scenario.gait.control_rate.si); }

void validate_kinematic(const dsl::LoadedScenario& loaded, const model::Model&) {
  const auto& g = loaded.scenario.gait;
  const double delay_ticks = g.plant.delay.si * g.control_rate.si;
  if (std::abs(delay_ticks - std::round(delay_ticks)) > 1e-6)
    throw InputError(dsl::source_of(loaded, "gait.plant.delay"), "gait.plant.delay", "the delay is not a whole number of control periods", "");
}

PlantDeclaration declare_kinematic(const dsl::LoadedScenario& loaded, const model::Model& model) {
  return {sim::KinematicPlant::declaration(seam::layout_of(model)), control_clock(loaded), 1, false, false};
}

std::unique_ptr<PlantRig> open_kinematic(const dsl::LoadedScenario& loaded, const model::Model& model, const pneumatics::PneumaticModel*,
                                         const std::vector<double>& q0) {
  const auto clock = control_clock(loaded);
  sim::KinematicPlantOptions o;
  o.lag = loaded.scenario.gait.plant.lag.si;
  o.delay = clock.ticks("gait.plant.delay", loaded.scenario.gait.plant.delay.si);
  o.initial = q0;
  return std::make_unique<KinematicRig>(seam::layout_of(model), clock, std::move(o));
}

}  // namespace

Backend kinematic_backend() { return {dsl::BackendKind::Kinematic, validate_kinematic, declare_kinematic, open_kinematic}; }

}  // namespace blaberus::assemble
