// The ik_validation task: the seed's network validation (section 3.5, figures 26-32). Each
// leg's desired foot loop goes through every chosen IK method, then forward kinematics; the
// actual path, the x/y/z error against time and a table of errors are written.
#include <fmt/format.h>

#include "common/atomic_file.h"
#include "ik/seed_paths.h"
#include "kinematics/forward.h"
#include "plot/figure.h"
#include "tasks/figure_formats.h"
#include "assemble/ik_setup.h"
#include "tasks/ik_support.h"

namespace blaberus::tasks {
namespace {

constexpr double kIn = 0.0254;

// The seed's reported error bands for its networks (section 3.5.2).
const char* seed_band(const std::string& type) {
  return type == "front" ? "-0.2..0.2 (fig. 30)" : type == "middle" ? "-0.05..0.05 (fig. 31)" : "-0.05..0.1 (fig. 32)";
}

struct MethodRun {
  std::string name;  // "nn", "mmp", "seed_nn"
  std::vector<Eigen::Vector3d> actual;
  std::vector<ik::JointVector> q;
  std::vector<ik::IkStatus> status;
};

MethodRun run_method(const std::string& name, ik::LegSolver solver, const ik::FootLoop& loop) {
  MethodRun r{name, {}, {}, {}};
  for (const auto& p : loop.p) {
    const ik::JointVector q = solver.solve(p);
    r.q.push_back(q);
    r.status.push_back(solver.last_status());
    r.actual.push_back(kinematics::foot_position(solver.leg(), ik::as_span(q)));
  }
  return r;
}

void write_csv(const std::filesystem::path& path, const model::LegModel& leg, const ik::FootLoop& loop, const std::vector<MethodRun>& runs) {
  AtomicOutput out(path);
  auto& os = out.stream();
  os << "t [s],phase,desired x [in],desired y [in],desired z [in]";
  for (const auto& r : runs) {
    for (const char* a : {"x", "y", "z"}) os << "," << r.name << " " << a << " [in]";
    for (const char* a : {"x", "y", "z"}) os << "," << r.name << " error " << a << " [in]";
    for (const auto& j : leg.joints) os << "," << r.name << " " << j << " [deg]";
    os << "," << r.name << " status";
  }
  os << "\n";
  std::string line;
  for (std::size_t i = 0; i < loop.p.size(); ++i) {
    line.clear();
    const Eigen::Vector3d d = loop.p[i] / kIn;
    fmt::format_to(std::back_inserter(line), "{:.6f},{},{:.6f},{:.6f},{:.6f}", loop.t[i], loop.swing[i] ? "swing" : "stance", d.x(), d.y(), d.z());
    for (const auto& r : runs) {
      const Eigen::Vector3d a = r.actual[i] / kIn;
      const Eigen::Vector3d e = a - d;
      fmt::format_to(std::back_inserter(line), ",{:.6f},{:.6f},{:.6f},{:.6e},{:.6e},{:.6e}", a.x(), a.y(), a.z(), e.x(), e.y(), e.z());
      for (Eigen::Index j = 0; j < r.q[i].size(); ++j) fmt::format_to(std::back_inserter(line), ",{:.6f}", r.q[i](j) * 180 / M_PI);
      fmt::format_to(std::back_inserter(line), ",{}", ik::status_name(r.status[i]));
    }
    os << line << "\n";
  }
  out.commit();
}

std::vector<std::filesystem::path> write_figures(TaskContext& ctx, const std::string& leg, const ik::FootLoop& loop,
                                                 const std::vector<MethodRun>& runs) {
  const auto formats = figure_formats(ctx.loaded.scenario.output);
  plot::Figure path;
  path.title = fmt::format("Desired and actual foot path of leg {} (side view)", leg);
  path.xlabel = "x [in]";
  path.ylabel = "z [in]";
  path.equal_aspect = true;
  plot::Series desired;
  desired.label = "desired";
  desired.colour = 6;
  for (const auto& p : loop.p) {
    desired.x.push_back(p.x() / kIn);
    desired.y.push_back(p.z() / kIn);
  }
  desired.x.push_back(desired.x.front());  // close the loop
  desired.y.push_back(desired.y.front());
  path.series.push_back(desired);
  for (std::size_t m = 0; m < runs.size(); ++m) {
    plot::Series s;
    s.label = "actual, " + runs[m].name;
    s.style = plot::Series::Style::Points;
    s.colour = static_cast<int>(m);
    s.width = 1.5;
    for (const auto& a : runs[m].actual) {
      s.x.push_back(a.x() / kIn);
      s.y.push_back(a.z() / kIn);
    }
    path.series.push_back(s);
  }
  const std::string path_stem = "ik_path_" + leg;
  plot::save_figure(path, ctx.run.figures_dir() / path_stem, formats);

  plot::MultiFigure err;
  err.title = fmt::format("Foot position error of leg {} (actual - desired)", leg);
  err.share_x = true;
  for (int a = 0; a < 3; ++a) {
    plot::Figure f;
    f.xlabel = "time [s]";
    f.ylabel = fmt::format("{} error [in]", "xyz"[a]);
    for (std::size_t m = 0; m < runs.size(); ++m) {
      plot::Series s;
      s.label = runs[m].name;
      s.colour = static_cast<int>(m);
      for (std::size_t i = 0; i < loop.p.size(); ++i) {
        s.x.push_back(loop.t[i]);
        s.y.push_back((runs[m].actual[i](a) - loop.p[i](a)) / kIn);
      }
      f.series.push_back(s);
    }
    err.panels.push_back(std::move(f));
  }
  const std::string err_stem = "ik_error_" + leg;
  plot::save_figure(err, ctx.run.figures_dir() / err_stem, formats);
  return {std::filesystem::path("figures") / (path_stem + ".png"), std::filesystem::path("figures") / (err_stem + ".png")};
}

ik::LegSolver seed_network_solver(const dsl::LoadedScenario& loaded, const model::LegModel& leg, const std::string& file) {
  const std::string key = "ik_validation.seed_networks." + leg.type;
  const auto path = dsl::path_from_key(loaded, key, file);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(dsl::source_of(loaded, key), key, "weights file '" + file + "' not found", "looked for " + path.string());
  auto w = ik::load_weights(path);
  // The printed networks are tied to no model or ROM set; their leg type and joints must still fit.
  if (w.leg_type != leg.type || !ik::same_joints(w, leg))
    throw InputError(dsl::source_of(loaded, key), key, "'" + file + "' is a " + w.leg_type + "-leg network, not one for leg " + leg.name, "");
  return ik::LegSolver::network(leg, std::move(w));
}

}  // namespace

void validate_ik_validation(const dsl::LoadedScenario& loaded, const model::Model& model) {
  const auto& v = loaded.scenario.ik_validation;
  std::vector<Diagnostic> diags;
  if (v.legs.empty()) diags.push_back({dsl::source_of(loaded, "ik_validation.legs"), "ik_validation.legs", "no legs to validate", ""});
  if (v.methods.empty()) diags.push_back({dsl::source_of(loaded, "ik_validation.methods"), "ik_validation.methods", "no IK methods to compare", ""});
  for (std::size_t i = 0; i < v.legs.size(); ++i) {
    const auto* leg = model.find_leg(v.legs[i]);
    if (!leg || leg->side != model::Side::Right)
      diags.push_back({dsl::source_of(loaded, fmt::format("ik_validation.legs[{}]", i)), "ik_validation.legs",
                       "'" + v.legs[i] + "' is not a right-side leg of this robot", "the seed's paths are for RF, RM and RR"});
  }
  std::vector<std::string> legs;
  for (const auto& l : v.legs)
    if (model.find_leg(l)) legs.push_back(l);
  for (const auto m : v.methods)
    if (m == dsl::IkMethod::Nn && loaded.scenario.ik.method != dsl::IkMethod::Nn) {
      // The networks are named in ik.weights whichever ik.method the scenario uses elsewhere
      // (with ik.method nn, check_ik_config below checks them).
      for (const auto& l : legs) {
        try {
          assemble::make_leg_solver(loaded, model, model.leg(l), dsl::IkMethod::Nn);
        } catch (const InputError& e) {
          diags.insert(diags.end(), e.diagnostics().begin(), e.diagnostics().end());
        }
      }
    }
  assemble::check_ik_config(loaded, model, legs, diags);
  for (const auto& [type, file] : v.seed_networks) {
    bool used = false;
    for (const auto& l : legs)
      if (model.leg(l).type == type) {
        used = true;
        try {
          seed_network_solver(loaded, model.leg(l), file);
        } catch (const InputError& e) {
          diags.insert(diags.end(), e.diagnostics().begin(), e.diagnostics().end());
        }
      }
    if (!used)
      diags.push_back({dsl::source_of(loaded, "ik_validation.seed_networks." + type), "ik_validation.seed_networks." + type,
                       "no validated leg is of type '" + type + "'", ""});
  }
  if (!diags.empty()) throw InputError(std::move(diags));
}

bool run_ik_validation(TaskContext& ctx) {
  const auto& v = ctx.loaded.scenario.ik_validation;
  std::vector<record::Metric> metrics;
  std::vector<std::filesystem::path> figures;
  nlohmann::ordered_json table = nlohmann::ordered_json::object();
  for (const auto& name : v.legs) {
    if (ctx.stop) return false;
    const auto& leg = ctx.model.leg(name);
    const auto loop = ik::sample_loop(ik::seed_path(leg.type), v.samples, v.period.si);
    std::vector<MethodRun> runs;
    for (const auto m : v.methods) {
      const std::string mname = m == dsl::IkMethod::Nn ? "nn" : "mmp";
      runs.push_back(run_method(mname, assemble::make_leg_solver(ctx.loaded, ctx.model, leg, m), loop));
    }
    if (auto it = v.seed_networks.find(leg.type); it != v.seed_networks.end())
      runs.push_back(run_method("seed_nn", seed_network_solver(ctx.loaded, leg, it->second), loop));
    write_csv(ctx.run.file("ik_validation_" + name + ".csv"), leg, loop, runs);
    const auto f = write_figures(ctx, name, loop, runs);
    figures.insert(figures.end(), f.begin(), f.end());

    nlohmann::ordered_json leg_json;
    for (const auto& r : runs) {
      Eigen::Vector3d max_abs = Eigen::Vector3d::Zero(), sum_abs = Eigen::Vector3d::Zero();
      Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = Eigen::Vector3d::Constant(-INFINITY);
      int out_of_rom = 0, failed = 0;
      double rom_excess = 0.0;
      for (std::size_t i = 0; i < loop.p.size(); ++i) {
        const Eigen::Vector3d e = (r.actual[i] - loop.p[i]) / kIn;
        max_abs = max_abs.cwiseMax(e.cwiseAbs());
        sum_abs += e.cwiseAbs();
        lo = lo.cwiseMin(e);
        hi = hi.cwiseMax(e);
        const auto [worst, excess] = ik::rom_violation(leg, ik::as_span(r.q[i]));
        if (worst >= 0) ++out_of_rom;
        rom_excess = std::max(rom_excess, excess);
        if (r.status[i] == ik::IkStatus::Singular || r.status[i] == ik::IkStatus::Unreachable) ++failed;
      }
      const Eigen::Vector3d mean_abs = sum_abs / static_cast<double>(loop.p.size());
      nlohmann::ordered_json mj;
      for (int a = 0; a < 3; ++a) {
        const std::string ax(1, "xyz"[a]);
        mj[ax] = {{"max_abs_in", max_abs(a)}, {"mean_abs_in", mean_abs(a)}, {"min_in", lo(a)}, {"max_in", hi(a)}};
        const bool seed_col = r.name == "nn" || r.name == "seed_nn";
        metrics.push_back({fmt::format("{} {} max |error| {}", name, r.name, ax), max_abs(a), "in", seed_col ? seed_band(leg.type) : ""});
        metrics.push_back({fmt::format("{} {} mean |error| {}", name, r.name, ax), mean_abs(a), "in", ""});
      }
      mj["points_outside_rom"] = out_of_rom;
      mj["max_rom_excess_deg"] = rom_excess * 180 / M_PI;
      mj["points_not_solved"] = failed;
      metrics.push_back({fmt::format("{} {} points outside the ROM", name, r.name), static_cast<double>(out_of_rom), "points", ""});
      metrics.push_back({fmt::format("{} {} max ROM excess", name, r.name), rom_excess * 180 / M_PI, "deg",
                         r.name == "mmp" ? "about 3.5 at the path ends (issue estimate)" : ""});
      leg_json[r.name] = mj;
    }
    table[name] = leg_json;
  }
  write_file_atomic(ctx.run.file("ik_errors.json"), table.dump(2) + "\n");
  ctx.run.write_metrics(metrics);
  record::Report rep;
  rep.title = "IK validation: " + ctx.loaded.scenario.name;
  rep.summary = fmt::format(
      "Robot {}, ROM set '{}' (model {}). The seed's desired foot loops (section 3.5.1, BC frame, {} points per loop, one loop "
      "in {:g} s: swing over the first half, stance over the second) through each IK method, then forward kinematics. "
      "Errors are actual - desired; per-point data in ik_validation_<leg>.csv, the table in ik_errors.json.",
      ctx.model.name, ctx.model.rom_set, ctx.model.fingerprint, v.samples, v.period.si);
  rep.metrics = metrics;
  rep.figures = figures;
  ctx.run.write_report(rep);
  return true;
}

}  // namespace blaberus::tasks
