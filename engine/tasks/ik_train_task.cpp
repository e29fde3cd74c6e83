// The ik_train task: solve a grid of foot targets by MMP, train the leg type's network on those
// solutions (Levenberg-Marquardt, held-out validation set, fixed seed) and write the weights
// file into the run folder (`blaberus ik train` then installs it where the scenario says).
#include <fmt/format.h>

#include "common/version.h"
#include "ik/leg_training.h"
#include "assemble/ik_setup.h"
#include "tasks/ik_support.h"

namespace blaberus::tasks {
std::filesystem::path ik_train_install_path(const dsl::LoadedScenario& loaded) {
  return dsl::path_from_key(loaded, "ik_train.weights_out", loaded.scenario.ik_train.weights_out);
}

void validate_ik_train(const dsl::LoadedScenario& loaded, const model::Model& model) {
  const auto& t = loaded.scenario.ik_train;
  std::vector<Diagnostic> diags;
  const auto* leg = model.find_leg(t.leg);
  if (!leg || leg->side != model::Side::Right)
    diags.push_back({dsl::source_of(loaded, "ik_train.leg"), "ik_train.leg", "'" + t.leg + "' is not a right-side leg of this robot",
                     "networks are trained for RF, RM or RR; left legs use them mirrored"});
  const std::size_t before = diags.size();
  check_grid_box(loaded, t.box, "ik_train.box", diags);
  if (diags.size() == before) {
    const auto n = ik::grid_targets(grid_box(t.box)).size();
    if (n < 50) diags.push_back({dsl::source_of(loaded, "ik_train.box"), "ik_train.box", fmt::format("the box has only {} grid points", n), "use a larger box or a smaller spacing"});
  }
  if (t.weights_out.empty())
    diags.push_back({dsl::source_of(loaded, "ik_train"), "ik_train.weights_out", "no weights_out file named", "e.g. weights_out: ik/robot5_front.json"});
  assemble::check_ik_config(loaded, model, {t.leg}, diags);
  if (!diags.empty()) throw InputError(std::move(diags));
}

bool run_ik_train(TaskContext& ctx) {
  const auto& t = ctx.loaded.scenario.ik_train;
  const auto& leg = ctx.model.leg(t.leg);
  ik::LegTrainingSettings s;
  s.box = grid_box(t.box);
  s.mmp = assemble::mmp_options(ctx.loaded.scenario.ik.mmp, leg);
  s.training.hidden = t.hidden > 0 ? t.hidden : ik::seed_hidden_size(leg.type);
  s.training.seed = ctx.loaded.scenario.seed;
  s.training.validation_fraction = t.validation_fraction;
  s.training.max_iterations = t.max_iterations;
  s.training.max_validation_fails = t.max_validation_fails;
  s.training.restarts = t.restarts;
  s.rom_margin = t.rom_margin.si;
  const auto trained_leg = ik::train_leg(
      leg, s, &ctx.stop, [&](std::size_t d, std::size_t n) { ctx.progress.update("MMP grid " + t.leg, d, n); },
      [&](int i, int n) { ctx.progress.update("train " + leg.type, static_cast<std::size_t>(i), static_cast<std::size_t>(n)); });
  ctx.progress.finish();
  if (trained_leg.stopped) return false;
  const auto& grid = trained_leg.grid;
  const auto& trained = trained_leg.trained;
  const auto& opts = s.training;
  write_grid_csv(ctx.run.file("ik_grid_" + t.leg + ".csv"), leg, grid);
  const auto figure = write_grid_figure(ctx, leg, grid, "ik_grid_" + t.leg);

  ik::NetworkWeights w = ik::weights_of(leg, ctx.model.rom_set, s, trained_leg);
  w.fingerprint = ctx.model.fingerprint;
  w.leg_fingerprint = model::leg_fingerprint(ik::right_leg_of_type(ctx.model, leg.type));
  w.source = fmt::format("trained by blaberus {} ({}) from scenario {}", kEngineVersion, kGitHash, ctx.loaded.file.filename().string());
  const double deg = 180.0 / M_PI;
  std::vector<double> val_max;
  for (Eigen::Index i = 0; i < trained.validation_max_abs.size(); ++i) val_max.push_back(trained.validation_max_abs(i) * deg);
  ik::save_weights(w, ctx.run.file("weights.json"));

  std::vector<record::Metric> metrics{
      {t.leg + " grid targets", static_cast<double>(grid.size()), "", ""},
      {t.leg + " training samples", static_cast<double>(trained.train_samples), "", ""},
      {t.leg + " validation samples", static_cast<double>(trained.validation_samples), "", ""},
      {t.leg + " hidden units", static_cast<double>(opts.hidden), "", leg.type == "front" ? "15" : leg.type == "middle" ? "12" : "9"},
      {t.leg + " LM iterations", static_cast<double>(trained.iterations), "", ""},
      {t.leg + " training RMSE", trained.train_rmse * deg, "deg", ""},
      {t.leg + " validation RMSE", trained.validation_rmse * deg, "deg", ""},
  };
  for (int i = 0; i < leg.dof(); ++i)
    metrics.push_back({fmt::format("{} validation max |error| {}", t.leg, leg.joints[static_cast<std::size_t>(i)]),
                       val_max[static_cast<std::size_t>(i)], "deg", ""});
  ctx.run.write_metrics(metrics);
  record::Report rep;
  rep.title = "IK network training: " + ctx.loaded.scenario.name;
  rep.summary = fmt::format("Leg {} ({} type), ROM set '{}', model {}. {} of {} MMP grid targets kept (on target, at most {:g} deg "
                            "outside the ROM); {} held out for validation. Weights: weights.json (`blaberus ik train` installs it "
                            "as {}).",
                            t.leg, leg.type, ctx.model.rom_set, ctx.model.fingerprint, trained_leg.kept, grid.size(),
                            t.rom_margin.si * deg, trained.validation_samples, t.weights_out);
  rep.metrics = metrics;
  rep.figures = {figure};
  ctx.run.write_report(rep);
  return true;
}

}  // namespace blaberus::tasks
