// Muscle force maps (seed figure 42): force against contraction at the measured pressures for
// each force model, with the shipped (robot-file) parameters, drawn over the measured points;
// and each model refitted to the data with its in-sample and leave-one-pressure-out errors.
#include <fmt/format.h>

#include <cmath>

#include "pneumatics/force_map.h"
#include "plot/figure.h"
#include "tasks/figure_formats.h"
#include "assemble/scenario_pneumatics.h"
#include "record/columns_csv.h"
#include "tasks/task.h"

namespace blaberus::tasks {
namespace {

pneumatics::ForceMap load_map(const dsl::LoadedScenario& loaded) {
  const auto& cfg = loaded.scenario.muscle_force_map;
  const auto path = dsl::path_from_key(loaded, "muscle_force_map.data", cfg.data);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(dsl::source_of(loaded, "muscle_force_map.data"), "muscle_force_map.data", "force map file '" + path.string() + "' not found",
                     "the path is relative to the file that names it");
  return pneumatics::read_force_map(path, cfg.nominal_length.si);
}

}  // namespace

void validate_force_map(const dsl::LoadedScenario& loaded, const model::Model&) {
  const auto& cfg = loaded.scenario.muscle_force_map;
  const auto type = assemble::scenario_muscle_type(loaded, "muscle_force_map.muscle_type", cfg.muscle_type);
  if (!type.has_sarosi)
    throw InputError(dsl::source_of(loaded, "robot.pneumatics.muscle_types." + cfg.muscle_type), "robot.pneumatics.muscle_types." + cfg.muscle_type,
                     "the muscle type has no sarosi coefficients to draw", "fit them with `blaberus pneumatics fit`");
  (void)load_map(loaded);
}

bool run_force_map(TaskContext& ctx) {
  const auto& loaded = ctx.loaded;
  const auto& cfg = loaded.scenario.muscle_force_map;
  const auto type = assemble::scenario_muscle_type(loaded, "muscle_force_map.muscle_type", cfg.muscle_type);
  const auto map = load_map(loaded);
  const auto pressures = map.pressures();
  const dsl::ForceModelKind kinds[] = {dsl::ForceModelKind::TonduLopez, dsl::ForceModelKind::Sarosi};

  std::vector<record::Metric> metrics;
  std::vector<double> c_model, c_p, c_h, c_f;  // the drawn curves as signals
  std::vector<std::filesystem::path> figures;
  const auto formats = figure_formats(loaded.scenario.output);
  for (std::size_t k = 0; k < 2; ++k) {
    const auto kind = kinds[k];
    const std::string name = dsl::enum_name(kind);
    ctx.progress.update("fit " + name, k, 2);
    const auto fit = pneumatics::fit_force_model(map, type, kind);
    if (ctx.stop) return false;
    const double shipped = pneumatics::force_rmse(type, kind, map.points);
    metrics.push_back({name + " RMSE, shipped parameters", shipped, "N", ""});
    metrics.push_back({name + " RMSE, refitted (in-sample)", fit.rmse_in_sample, "N", ""});
    metrics.push_back({name + " RMSE, leave-one-pressure-out", fit.rmse_cross, "N", ""});

    plot::Figure f;
    f.title = fmt::format("{}: force against contraction ({} model, shipped parameters; like seed figure 42)", type.name,
                          kind == dsl::ForceModelKind::TonduLopez ? "Tondu-Lopez eq. 40" : "Sarosi");
    f.xlabel = "contraction h [%]";
    f.ylabel = "force [N]";
    for (std::size_t i = 0; i < pressures.size(); ++i) {
      plot::Series line, pts;
      line.label = fmt::format("{:g} kPa", pressures[i] / 1e3);
      line.colour = static_cast<int>(i);
      for (int s = 0; s <= 120; ++s) {
        const double h = -type.max_stretch + (type.max_contraction + 0.02 + type.max_stretch) * s / 120.0;
        const double force = std::max(0.0, pneumatics::muscle_force(type, kind, pressures[i], h));
        line.x.push_back(100 * h);
        line.y.push_back(force);
        c_model.push_back(static_cast<double>(k));
        c_p.push_back(pressures[i] / 1e3);
        c_h.push_back(h);
        c_f.push_back(force);
      }
      pts.colour = static_cast<int>(i);
      pts.style = plot::Series::Points;
      pts.width = 3.0;
      for (const auto& p : map.points)
        if (p.p_gauge == pressures[i]) {
          pts.x.push_back(100 * p.h);
          pts.y.push_back(p.force);
        }
      f.series.push_back(std::move(line));
      f.series.push_back(std::move(pts));
    }
    const std::string stem = "force_map_" + name;
    plot::save_figure(f, ctx.run.figures_dir() / stem, formats);
    figures.push_back(std::filesystem::path("figures") / (stem + ".png"));
  }
  ctx.progress.finish();
  record::write_columns_csv(ctx.run.file("force_curves.csv"), {"model (0 tondu_lopez, 1 sarosi)", "p_gauge [kPa]", "h [1]", "force [N]"},
                    {&c_model, &c_p, &c_h, &c_f});
  ctx.run.write_metrics(metrics);
  record::Report rep;
  rep.title = "Muscle force map: " + loaded.scenario.name;
  std::string source;
  for (const auto& c : map.comments) source += (source.empty() ? "" : " ") + c;
  rep.summary = fmt::format(
      "Muscle type '{}' of the robot file against {} measured points at {} gauge pressures ({}). Lines: the model with the shipped "
      "parameters; points: the measurements. Curves: force_curves.csv. Data: {}",
      type.name, map.points.size(), pressures.size(), map.file.filename().string(), source);
  rep.metrics = metrics;
  rep.figures = figures;
  ctx.run.write_report(rep);
  return true;
}

}  // namespace blaberus::tasks
