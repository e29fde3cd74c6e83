#include "tasks/gait_sim.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "control/walking_controller.h"
#include "sim/kinematic_plant.h"
#include "tasks/ik_support.h"

namespace blaberus::tasks {

GaitPlan plan_gait(const dsl::LoadedScenario& loaded, const model::Model& model) {
  const auto& g = loaded.scenario.gait;
  GaitPlan plan;
  for (const auto& leg : model.legs) {
    const gait::FootPath path = gait::foot_path(g, leg);
    const std::string key = "gait." + leg.type;
    if (!(path.stroke() > 0) || !(path.zmax >= path.ground))
      throw InputError(source_of(loaded, key), key,
                       fmt::format("leg {}: the AEP must lie ahead of the PEP and zmax at or above the ground", leg.name),
                       "stance runs from aep back to pep");
    const gait::WorkspaceCheck ws(leg, g.workspace_margin.si);
    gait::check_points(ws, gait::cycle_points(path, 24), "nominal cycle", plan.report);
    gait::PepRange range{path.pep, path.pep};
    if (!plan.report.error && g.generator == dsl::GaitGenerator::Cruse) {
      range = gait::pep_range(ws, path, g.cruse.min_stroke.si);
      gait::check_points(ws, gait::swing_points(path, range.lo, 16), "swing from the lowest PEP target", plan.report);
      gait::check_points(ws, gait::swing_points(path, range.hi, 16), "swing from the highest PEP target", plan.report);
    }
    if (plan.report.error)
      throw InputError(source_of(loaded, key), key, plan.report.error->str() + ", beyond the workspace margin",
                       fmt::format("move the path into the workspace of ROM set '{}' or raise gait.workspace_margin", model.rom_set));
    plan.paths.push_back(path);
    plan.pep_ranges.push_back(range);
  }
  return plan;
}

std::vector<double> initial_phases(const dsl::Scenario& s) {
  if (!s.gait.cruse.initial_phases.empty()) return s.gait.cruse.initial_phases;
  std::mt19937_64 rng(s.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> p(6);
  for (auto& v : p) v = u(rng);
  return p;
}

namespace {

struct LegSignals {
  record::SignalId stance, pep, tx, ty, tz, fx, fy, fz;
};

}  // namespace

GaitSimResult simulate_gait(const dsl::LoadedScenario& loaded, const model::Model& model, const GaitPlan& plan,
                            const GaitSimOptions& options) {
  const auto& s = loaded.scenario;
  const auto& g = s.gait;
  const auto clock = sim::Clock::from_hz(g.control_rate.si);
  const int nlegs = static_cast<int>(model.legs.size());

  control::WalkingControllerSetup setup;
  setup.model = &model;
  setup.paths = plan.paths;
  setup.pep_ranges = plan.pep_ranges;
  setup.gait = &g;
  if (g.generator == dsl::GaitGenerator::Cruse) setup.initial_phases = initial_phases(s);
  for (const auto& leg : model.legs) setup.solvers.push_back(make_leg_solver(loaded, model, leg, s.ik.method));
  setup.control_dt = clock.tick_seconds();  // the control period is one base tick

  // The controller solves its first pose when it is made, and the plant starts in that pose so
  // the run has no start-up transient. The kinematic plant accepts position targets whatever its
  // options, so a default one answers the controller's interface question.
  const sim::PlantLayout layout = sim::layout_of(model);
  control::WalkingController ctl(std::move(setup), sim::KinematicPlant(layout, clock));
  sim::KinematicPlantOptions po;
  po.lag = g.plant.lag.si;
  po.delay = clock.ticks("gait.plant.delay", g.plant.delay.si);
  po.initial.assign(ctl.joint_targets().begin(), ctl.joint_targets().end());
  sim::KinematicPlant plant(layout, clock, po);
  const sim::Rate control = clock.rate_from_ticks("control period", 1);
  const sim::Rate log = clock.rate_from_hz("log period", g.log_rate.si);
  const std::int64_t decimation = log.period();

  GaitSimResult out;
  out.pep.resize(static_cast<std::size_t>(nlegs));
  out.target.resize(static_cast<std::size_t>(nlegs));
  out.foot.resize(static_cast<std::size_t>(nlegs));

  std::vector<LegSignals> sig(static_cast<std::size_t>(nlegs));
  std::vector<record::SignalId> qsig(static_cast<std::size_t>(model.joint_count()));
  record::SignalId speed_sig;
  auto* reg = options.registry;
  if (reg) {
    const int d = static_cast<int>(decimation);
    speed_sig = reg->add("gait.stance_speed", "m/s", d);
    for (int l = 0; l < nlegs; ++l) {
      const std::string p = "gait." + model.legs[static_cast<std::size_t>(l)].name + ".";
      auto& ls = sig[static_cast<std::size_t>(l)];
      ls.stance = reg->add(p + "stance", "1", d);
      ls.pep = reg->add(p + "pep_target", "m", d);
      ls.tx = reg->add(p + "target.x", "m", d);
      ls.ty = reg->add(p + "target.y", "m", d);
      ls.tz = reg->add(p + "target.z", "m", d);
      ls.fx = reg->add(p + "foot.x", "m", d);
      ls.fy = reg->add(p + "foot.y", "m", d);
      ls.fz = reg->add(p + "foot.z", "m", d);
    }
    for (int j = 0; j < model.joint_count(); ++j) qsig[static_cast<std::size_t>(j)] = reg->add("joint." + plant.layout().joint_name(j) + ".q", "rad", d);
    reg->freeze();
  }

  std::int64_t step = 0;
  sim::RunLoop loop(plant, control);
  sim::RunOptions ro;
  ro.duration = clock.ticks("gait.duration", g.duration.si);
  ro.stop = options.stop;
  out.run = loop.run(ro, [&](const sim::Sensors& sensors, sim::Commands& cmd) {
    ctl(sensors, cmd);
    const double t = sensors.time.seconds;
    if (step % decimation == 0) {
      const auto& targets = ctl.foot_targets();
      const auto& feet = ctl.feet_measured();
      if (options.keep_traces) {
        out.t.push_back(t);
        for (int l = 0; l < nlegs; ++l) {
          const auto li = static_cast<std::size_t>(l);
          out.pep[li].push_back(ctl.pep_target(l));
          out.target[li].push_back(targets[li]);
          out.foot[li].push_back(feet[li]);
        }
      }
      if (reg) {
        reg->set(speed_sig, ctl.stance_speed());
        for (int l = 0; l < nlegs; ++l) {
          const auto li = static_cast<std::size_t>(l);
          const auto& ls = sig[li];
          reg->set(ls.stance, ctl.stance(l) ? 1.0 : 0.0);
          reg->set(ls.pep, ctl.pep_target(l));
          reg->set(ls.tx, targets[li].x());
          reg->set(ls.ty, targets[li].y());
          reg->set(ls.tz, targets[li].z());
          reg->set(ls.fx, feet[li].x());
          reg->set(ls.fy, feet[li].y());
          reg->set(ls.fz, feet[li].z());
        }
        for (int j = 0; j < model.joint_count(); ++j) reg->set(qsig[static_cast<std::size_t>(j)], sensors.joint(j).angle.value_or(std::nan("")));
        reg->sample(step, t);
      }
    }
    ++step;
  });
  out.events = ctl.gait().events();
  out.ik_off_target = ctl.ik_off_target();
  out.end_time = clock.seconds(out.run.end);
  gait::CruseGait* cruse = ctl.cruse();
  for (int l = 0; l < nlegs; ++l) {
    out.clamps.push_back(cruse ? cruse->clamp_count(l) : 0);
    out.held.push_back(cruse ? cruse->held_ticks(l) : 0);
  }
  return out;
}

}  // namespace blaberus::tasks
