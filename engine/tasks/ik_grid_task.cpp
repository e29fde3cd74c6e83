// The ik_grid task: reachable-point grids of the seed's section 3.2.2 (figures 21-24). Each
// leg's box of foot targets is solved by MMP from mid-range; the CSV keeps every target's status.
#include <fmt/format.h>

#include "assemble/ik_setup.h"
#include "tasks/ik_support.h"

namespace blaberus::tasks {

void validate_ik_grid(const dsl::LoadedScenario& loaded, const model::Model& model) {
  const auto& g = loaded.scenario.ik_grid;
  std::vector<Diagnostic> diags;
  if (g.legs.empty()) diags.push_back({dsl::source_of(loaded, "ik_grid.legs"), "ik_grid.legs", "no legs to solve", ""});
  for (std::size_t i = 0; i < g.legs.size(); ++i)
    if (!model.find_leg(g.legs[i]))
      diags.push_back({dsl::source_of(loaded, fmt::format("ik_grid.legs[{}]", i)), "ik_grid.legs", "unknown leg '" + g.legs[i] + "'",
                       "legs are RF, RM, RR, LF, LM, LR"});
  for (const auto& [type, box] : g.boxes) {
    const std::string key = "ik_grid.boxes." + type;
    if (type != "front" && type != "middle" && type != "rear")
      diags.push_back({dsl::source_of(loaded, key), key, "unknown leg type '" + type + "'", "leg types are front, middle, rear"});
    check_grid_box(loaded, box, key, diags);
  }
  assemble::check_ik_config(loaded, model, g.legs, diags);
  if (!diags.empty()) throw InputError(std::move(diags));
}

bool run_ik_grid(TaskContext& ctx) {
  const auto& g = ctx.loaded.scenario.ik_grid;
  std::vector<record::Metric> metrics;
  std::vector<std::filesystem::path> figures;
  std::string boxes;
  for (const auto& name : g.legs) {
    const auto& leg = ctx.model.leg(name);
    auto it = g.boxes.find(leg.type);
    const dsl::GridBoxConfig cfg = it != g.boxes.end() ? it->second : default_grid_box(leg.type);
    const auto grid = ik::solve_grid(leg, grid_box(cfg), assemble::mmp_options(ctx.loaded.scenario.ik.mmp, leg), &ctx.stop,
                                     [&](std::size_t d, std::size_t t) { ctx.progress.update("ik grid " + name, d, t); });
    ctx.progress.finish();
    if (ctx.stop) return false;
    write_grid_csv(ctx.run.file("ik_grid_" + name + ".csv"), leg, grid);
    figures.push_back(write_grid_figure(ctx, leg, grid, "ik_grid_" + name));
    std::array<int, 4> count{};
    double worst_error = 0.0;
    for (const auto& p : grid) {
      ++count[static_cast<std::size_t>(p.result.status)];
      if (p.result.on_target()) worst_error = std::max(worst_error, p.result.error);
    }
    metrics.push_back({name + " grid targets", static_cast<double>(grid.size()), "", ""});
    for (auto s : {ik::IkStatus::Ok, ik::IkStatus::OutOfRom, ik::IkStatus::Singular, ik::IkStatus::Unreachable})
      metrics.push_back({fmt::format("{} grid {}", name, ik::status_name(s)), static_cast<double>(count[static_cast<std::size_t>(s)]), "targets", ""});
    metrics.push_back({name + " grid worst FK error on target", worst_error / 0.0254, "in", ""});
    boxes += fmt::format(" {}: x {:g}..{:g}, y {:g}..{:g}, z {:g}..{:g} in, spacing {:g} in.", name, cfg.x[0].si / 0.0254,
                         cfg.x[1].si / 0.0254, cfg.y[0].si / 0.0254, cfg.y[1].si / 0.0254, cfg.z[0].si / 0.0254,
                         cfg.z[1].si / 0.0254, cfg.spacing.si / 0.0254);
  }
  ctx.run.write_metrics(metrics);
  record::Report rep;
  rep.title = "Reachable-point grids: " + ctx.loaded.scenario.name;
  rep.summary = fmt::format("Robot {}, ROM set '{}' (model {}); every target solved by MMP from mid-range. Boxes (BC frame):{} "
                            "Per-target results: ik_grid_<leg>.csv.",
                            ctx.model.name, ctx.model.rom_set, ctx.model.fingerprint, boxes);
  rep.metrics = metrics;
  rep.figures = figures;
  ctx.run.write_report(rep);
  return true;
}

}  // namespace blaberus::tasks
