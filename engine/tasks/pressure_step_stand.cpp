#include "tasks/pressure_step_stand.h"

#include <cmath>

#include "common/errors.h"
#include "seam/run_loop.h"
#include "sim/joint_rig_plant.h"

namespace blaberus::tasks {
namespace {

// Lines are two per joint, the flexor first (pneumatics/pneumatic_model.h).
seam::Muscle muscle_of(std::size_t line) { return line % 2 == 0 ? seam::Muscle::Flexor : seam::Muscle::Extensor; }

}  // namespace

LineRun run_blocked_line(const BlockedLineStand& st, const LineDrive& drive, const std::atomic<bool>* stop) {
  const auto& pm = *st.pm;
  const std::size_t nl = pm.lines.size(), tested = static_cast<std::size_t>(st.line);
  sim::JointRigOptions o;
  o.joint = -1;  // every joint clamped: each line is a blocked chamber
  o.initial_q = st.q;
  o.initial_gauge.assign(nl, st.others_gauge);
  o.initial_gauge[tested] = drive.start_gauge;
  o.pneumatic = st.pneumatic;
  sim::JointRigPlant plant(pm, st.layout, o);
  const control::PressureLoop loop(pm, st.loop);
  const double atm = pm.atmosphere, dt = static_cast<double>(st.control_ticks) * st.pneumatic.substep;

  // The controller as the robot's would run it: line pressures and joint angles read, each line's
  // rate from successive readings; the joints are still, so no volume rate.
  std::vector<double> last(nl, NAN);
  std::vector<double> duties(2 * nl, 0.0);
  std::vector<double> q(st.q.size(), 0.0);
  PressureDemand now;
  const auto controller = [&](const seam::Sensors& sensors, seam::Commands& cmd) {
    const double t = plant.seconds_at(sensors.time.ticks);
    now = drive.demand(t);
    for (int j = 0; j < sensors.joint_count(); ++j) q[static_cast<std::size_t>(j)] = sensors.joint(j).angle.value_or(st.q[static_cast<std::size_t>(j)]);
    for (std::size_t l = 0; l < nl; ++l) {
      const auto& line = pm.lines[l];
      const std::optional<double>& p = sensors.joint(line.joint).pressure(muscle_of(l));
      double* d = &duties[2 * l];
      d[0] = d[1] = 0.0;
      if (l == tested && drive.full_valve >= 0) {
        if (t >= drive.full_from) d[drive.full_valve] = 1.0;
        continue;
      }
      if (!p) continue;  // no reading: both valves closed
      const double rate = std::isfinite(last[l]) ? (*p - last[l]) / dt : 0.0;
      last[l] = *p;
      const control::LineReading reading{*p, pneumatics::line_volume(pm, line, q.data()), 0.0, rate};
      const PressureDemand want = l == tested ? now : PressureDemand{st.others_gauge, 0.0};
      const auto io = loop.duties(want.gauge + atm, want.rate, reading);
      d[0] = io[0];
      d[1] = io[1];
    }
    for (int j = 0; j < cmd.joint_count(); ++j) {
      const double* d = &duties[4 * static_cast<std::size_t>(j)];
      cmd.set_duties(j, {d[0], d[1], d[2], d[3]});
    }
  };
  LineRun r;
  r.name = drive.name;
  const auto observe = [&](const seam::StepView& v) {
    const std::optional<double>& p = v.sensors.joint(pm.lines[tested].joint).pressure(muscle_of(tested));
    r.t.push_back(plant.seconds_at(v.time.ticks));
    r.demand.push_back(now.gauge);
    r.pressure.push_back(p ? *p - atm : NAN);
    if (duties[2 * tested] > 0 && duties[2 * tested + 1] > 0) r.both_commanded = true;
  };
  seam::RunLoop run(plant, plant.clock().rate_from_ticks("pressure_step.control_rate", st.control_ticks));
  seam::RunOptions ro;
  ro.stop = stop;
  // Control ticks at 0, dt, ..., the first at or after the duration, inclusive.
  const auto periods = static_cast<seam::Ticks>(std::ceil(drive.duration / dt - 1e-9));
  ro.duration = periods * st.control_ticks + 1;
  const auto result = run.run(ro, controller, observe);
  if (result.status == seam::RunStatus::Interrupted) {
    r.interrupted = true;
    return r;
  }
  if (!result.ok()) throw RunError("the pressure step stand stopped in run " + drive.name + ": " + result.summary());
  r.interlock_conflicts = plant.pneumatic_state().interlock_conflicts;
  return r;
}

}  // namespace blaberus::tasks
