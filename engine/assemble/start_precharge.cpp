#include "assemble/start_precharge.h"

namespace blaberus::assemble {

StartPrecharge start_precharge(const dsl::LoadedScenario& loaded, const model::Model& model, const sim::RobotDynamics& dynamics,
                               const pneumatics::PneumaticModel& pm, const std::vector<double>& q0) {
  const auto& s = loaded.scenario;
  const auto& w = s.walking;
  StartPrecharge out;
  switch (w.initial.precharge) {
    case dsl::PrechargeKind::None: break;
    case dsl::PrechargeKind::Uniform: out.gauge.assign(static_cast<std::size_t>(pm.line_count()), w.initial.pressure.si); break;
    case dsl::PrechargeKind::InverseStatics: {
      const bool air = w.mode == dsl::WalkingMode::Air;
      const std::vector<char> on_ground(model.legs.size(), air ? 0 : 1);
      const double share = air ? 0.0 : w.mode == dsl::WalkingMode::Supported ? 1.0 - w.support_fraction : 1.0;
      out.load = sim::static_load(model, dynamics, q0, on_ground, share, s.dynamics.gravity.si);
      out.precharge = sim::precharge_pressures(pm, q0, out.load.torque, w.initial.pressure.si);
      out.gauge = out.precharge.gauge;
      break;
    }
  }
  return out;
}

}  // namespace blaberus::assemble
