#include "assemble/puppet_plan.h"

#include <fmt/format.h>

#include <cmath>

#include "assemble/controller_setup.h"
#include "assemble/gait_plan.h"
#include "common/errors.h"
#include "control/walking_controller.h"
#include "seam/commands.h"
#include "seam/interfaces.h"
#include "seam/sensors.h"

namespace blaberus::assemble {

puppet::PuppetFile plan_puppet(const dsl::LoadedScenario& loaded, const model::Model& model, double rate, double duration) {
  const auto& s = loaded.scenario;
  if (!s.walking.puppet.file.empty())
    throw InputError(dsl::source_of(loaded, "walking.puppet.file"), "walking.puppet.file", "the scenario plays a puppet file; plan makes one from its gait",
                     "--set walking.puppet.file= (empty)");
  const double control_rate = s.gait.control_rate.si;
  if (rate <= 0) rate = s.gait.log_rate.si;
  const double per_row = control_rate / rate;
  if (std::abs(per_row - std::round(per_row)) > 1e-9 || per_row < 1)
    throw InputError(SourceLoc{"--rate", 0, 0}, "--rate", fmt::format("{:g} Hz does not divide the control rate {:g} Hz", rate, control_rate),
                     "e.g. 100 Hz at a 1 kHz control rate (gait.control_rate)");
  if (duration <= 0) duration = s.task == dsl::TaskKind::Walking ? s.walking.duration.si : s.gait.duration.si;
  const double steps = duration * control_rate;
  if (!std::isfinite(steps) || steps < per_row || steps > 1e9)
    throw InputError(SourceLoc{"--duration", 0, 0}, "--duration", fmt::format("{:g} s is not at least one row of the file ({:g} s)", duration, 1 / rate), "");

  const auto plan = plan_gait(loaded, model);
  const double dt = 1.0 / control_rate;
  const seam::PlantLayout layout = seam::layout_of(model);
  // No plant: only the declaration the controller is built against (position targets, angles).
  const auto interfaces = seam::PlantInterfaces::uniform("offline", layout, seam::CommandInterface::Position, seam::JointSensor::Angle, {});
  control::WalkingController c(walking_controller_setup(loaded, model, plan, nullptr, dt, initial_pose(loaded, model)), interfaces);
  seam::Sensors sensors(layout);
  seam::Commands cmd(layout);

  puppet::PuppetFile p = puppet::empty_puppet(model, rate, true);
  p.source = fmt::format("planned offline from {} (gait {}, ik {}, control {:g} Hz)", loaded.file.string(), dsl::enum_name(s.gait.generator),
                         dsl::enum_name(s.ik.method), control_rate);
  const auto n = static_cast<std::int64_t>(std::llround(steps));
  const auto k = static_cast<std::int64_t>(std::llround(per_row));
  const std::size_t nl = model.legs.size();
  for (std::int64_t step = 0; step <= n; ++step) {
    sensors.time = {step, static_cast<double>(step) * dt};
    const auto q = c.joint_targets();  // where the joints are: where the last tick sent them
    for (int j = 0; j < layout.joint_count(); ++j) sensors.joint(j).angle = q[static_cast<std::size_t>(j)];
    c(sensors, cmd);
    if (step % k != 0) continue;
    p.q.insert(p.q.end(), c.joint_targets().begin(), c.joint_targets().end());
    for (std::size_t l = 0; l < nl; ++l) p.stance.push_back(c.stance(static_cast<int>(l)) ? 1 : 0);
  }
  return p;
}

}  // namespace blaberus::assemble
