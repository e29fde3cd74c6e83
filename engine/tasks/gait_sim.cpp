#include "tasks/gait_sim.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include "gait/cruse.h"
#include "gait/tripod.h"
#include "kinematics/forward.h"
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
  const double dt = clock.tick_seconds();
  const int nlegs = static_cast<int>(model.legs.size());

  std::unique_ptr<gait::Gait> gen;
  gait::CruseGait* cruse = nullptr;
  if (g.generator == dsl::GaitGenerator::Tripod) {
    gen = std::make_unique<gait::TripodGait>(plan.paths, g.tripod.period.si, g.tripod.stance_fraction);
  } else {
    auto o = gait::cruse_options(g, dt);
    o.pep_ranges = plan.pep_ranges;
    o.initial_phases = initial_phases(s);
    auto c = std::make_unique<gait::CruseGait>(plan.paths, o);
    cruse = c.get();
    gen = std::move(c);
  }

  std::vector<ik::LegSolver> solvers;
  for (const auto& leg : model.legs) solvers.push_back(make_leg_solver(loaded, model, leg, s.ik.method));

  // Start the plant in the pose of the first targets, so the run has no start-up transient.
  std::vector<double> q0(static_cast<std::size_t>(model.joint_count()));
  for (int l = 0; l < nlegs; ++l) {
    const auto q = solvers[static_cast<std::size_t>(l)].solve(gen->legs()[static_cast<std::size_t>(l)].target);
    for (int j = 0; j < model.legs[static_cast<std::size_t>(l)].dof(); ++j)
      q0[static_cast<std::size_t>(model.legs[static_cast<std::size_t>(l)].first_joint + j)] = q(j);
  }
  sim::KinematicPlantOptions po;
  po.lag = g.plant.lag.si;
  po.delay = clock.ticks("gait.plant.delay", g.plant.delay.si);
  po.initial = q0;
  sim::KinematicPlant plant(sim::layout_of(model), clock, po);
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

  auto timeline = g.timeline;
  std::stable_sort(timeline.begin(), timeline.end(), [](const auto& a, const auto& b) { return a.at.si < b.at.si; });
  std::size_t next_event = 0;
  std::vector<double> measured(static_cast<std::size_t>(nlegs));
  std::vector<Eigen::Vector3d> feet(static_cast<std::size_t>(nlegs));
  std::vector<double> q;
  std::int64_t step = 0;

  sim::RunLoop loop(plant, control);
  sim::RunOptions ro;
  ro.duration = clock.ticks("gait.duration", g.duration.si);
  ro.stop = options.stop;
  out.run = loop.run(ro, [&](const sim::Sensors& sensors, sim::Commands& cmd) {
    const double t = sensors.time.seconds;
    for (int l = 0; l < nlegs; ++l) {
      const auto& leg = model.legs[static_cast<std::size_t>(l)];
      q.resize(static_cast<std::size_t>(leg.dof()));
      for (int j = 0; j < leg.dof(); ++j) q[static_cast<std::size_t>(j)] = sensors.joint(leg.first_joint + j).angle.value_or(0.0);
      feet[static_cast<std::size_t>(l)] = kinematics::foot_position(leg, q);
      measured[static_cast<std::size_t>(l)] = feet[static_cast<std::size_t>(l)].x();
    }
    while (next_event < timeline.size() && timeline[next_event].at.si <= t + 0.5 * dt) {
      if (cruse && timeline[next_event].speed) cruse->command_speed(timeline[next_event].speed->si);
      ++next_event;
    }
    if (step > 0) gen->step(t, dt, measured);
    for (int l = 0; l < nlegs; ++l) {
      const auto& leg = model.legs[static_cast<std::size_t>(l)];
      auto& solver = solvers[static_cast<std::size_t>(l)];
      const Eigen::Vector3d& target = gen->legs()[static_cast<std::size_t>(l)].target;
      const ik::JointVector qs = solver.solve(target);
      if ((kinematics::foot_position(leg, ik::as_span(qs)) - target).norm() > 0.05 * 0.0254) ++out.ik_off_target;
      for (int j = 0; j < leg.dof(); ++j) cmd.set_position(leg.first_joint + j, qs(j));
    }
    if (step % decimation == 0) {
      if (options.keep_traces) {
        out.t.push_back(t);
        for (int l = 0; l < nlegs; ++l) {
          const auto li = static_cast<std::size_t>(l);
          out.pep[li].push_back(cruse ? cruse->pep_target(l) : plan.paths[li].pep);
          out.target[li].push_back(gen->legs()[li].target);
          out.foot[li].push_back(feet[li]);
        }
      }
      if (reg) {
        reg->set(speed_sig, cruse ? cruse->stance_speed() : plan.paths[0].stroke() / (g.tripod.period.si * g.tripod.stance_fraction));
        for (int l = 0; l < nlegs; ++l) {
          const auto li = static_cast<std::size_t>(l);
          const auto& ls = sig[li];
          const auto& c = gen->legs()[li];
          reg->set(ls.stance, c.stance ? 1.0 : 0.0);
          reg->set(ls.pep, cruse ? cruse->pep_target(l) : plan.paths[li].pep);
          reg->set(ls.tx, c.target.x());
          reg->set(ls.ty, c.target.y());
          reg->set(ls.tz, c.target.z());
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
  out.events = gen->events();
  out.end_time = clock.seconds(out.run.end);
  for (int l = 0; l < nlegs; ++l) {
    out.clamps.push_back(cruse ? cruse->clamp_count(l) : 0);
    out.held.push_back(cruse ? cruse->held_ticks(l) : 0);
  }
  return out;
}

}  // namespace blaberus::tasks
