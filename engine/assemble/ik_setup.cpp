#include "assemble/ik_setup.h"

#include <fmt/format.h>

#include <optional>
#include <system_error>

#include "common/errors.h"
#include "ik/network_cache.h"
#include "ik/weights_file.h"

namespace blaberus::assemble {

ik::MmpOptions mmp_options(const dsl::MmpConfig& cfg, const model::LegModel& leg) {
  ik::MmpOptions o;
  o.steps = cfg.steps;
  o.tolerance = cfg.tolerance.si;
  if (!cfg.stiffness_scale.empty()) {
    const ik::JointVector k = ik::joint_stiffness(leg, {});
    for (int i = 0; i < leg.dof(); ++i) {
      auto it = cfg.stiffness_scale.find(leg.joints[static_cast<std::size_t>(i)]);
      o.stiffness.push_back(k(i) * (it != cfg.stiffness_scale.end() ? it->second : 1.0));
    }
  }
  return o;
}

namespace {

const std::string& named_file(const dsl::IkWeightsConfig& w, const std::string& type) {
  return type == "front" ? w.front : type == "middle" ? w.middle : w.rear;
}

const dsl::GridBoxConfig& cache_box(const dsl::IkCacheConfig& c, const std::string& type) {
  return type == "front" ? c.front : type == "middle" ? c.middle : c.rear;
}

// The weights file named for the leg's type, loaded (nullopt: none named). A missing or
// invalid file is an InputError at the key that names it, then at the file.
std::optional<ik::NetworkWeights> load_named(const dsl::LoadedScenario& loaded, const model::LegModel& leg) {
  const std::string& file = named_file(loaded.scenario.ik.weights, leg.type);
  if (file.empty()) return std::nullopt;
  const std::string key = "ik.weights." + leg.type;
  const auto path = dsl::path_from_key(loaded, key, file);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(dsl::source_of(loaded, key), key, "weights file '" + file + "' not found", "looked for " + path.string());
  try {
    return ik::load_weights(path);
  } catch (const InputError& e) {
    std::vector<Diagnostic> d{{dsl::source_of(loaded, key), key, "weights file '" + file + "' is not a valid weights file", ""}};
    d.insert(d.end(), e.diagnostics().begin(), e.diagnostics().end());
    throw InputError(std::move(d));
  }
}

// check_fits at the key that named the file.
void check_named_fits(const dsl::LoadedScenario& loaded, const model::Model& model, const model::LegModel& leg, const ik::NetworkWeights& w) {
  const std::string key = "ik.weights." + leg.type;
  const std::string& file = named_file(loaded.scenario.ik.weights, leg.type);
  try {
    ik::check_fits(w, leg, model, dsl::path_from_key(loaded, key, file).string());
  } catch (const InputError& e) {
    std::vector<Diagnostic> d{{dsl::source_of(loaded, key), key, "weights file '" + file + "' does not fit leg " + leg.name, ""}};
    d.insert(d.end(), e.diagnostics().begin(), e.diagnostics().end());
    throw InputError(std::move(d));
  }
}

bool fits(const model::Model& model, const model::LegModel& leg, const ik::NetworkWeights& w) {
  try {
    ik::check_fits(w, leg, model, "");
    return true;
  } catch (const InputError&) {
    return false;
  }
}

ik::NetworkWeights network_from_cache(const dsl::LoadedScenario& loaded, const model::Model& model, const std::string& type) {
  const auto& c = loaded.scenario.ik.cache;
  const auto& leg = ik::right_leg_of_type(model, type);
  const auto folder = c.folder.empty() ? ik::default_cache_folder() : dsl::path_from_key(loaded, "ik.cache.folder", c.folder);
  const auto cached = ik::cached_network(folder, leg, model.rom_set, cache_settings(loaded, leg), [&](const std::string& key) {
    fmt::print(stderr, "note: training a {}-leg IK network for this geometry (cache key {}, in {}); later runs load it\n", type, key, folder.string());
  });
  return cached.weights;
}

}  // namespace

ik::GridBox grid_box(const dsl::GridBoxConfig& c) {
  return {Eigen::Vector3d(c.x[0].si, c.y[0].si, c.z[0].si), Eigen::Vector3d(c.x[1].si, c.y[1].si, c.z[1].si), c.spacing.si};
}

void check_grid_box(const dsl::LoadedScenario& loaded, const dsl::GridBoxConfig& c, const std::string& key, std::vector<Diagnostic>& diags) {
  const std::array<const std::array<dsl::Length, 2>*, 3> axes{&c.x, &c.y, &c.z};
  const std::size_t before = diags.size();
  for (std::size_t a = 0; a < 3; ++a)
    if ((*axes[a])[0].si > (*axes[a])[1].si) {
      const std::string k = key + "." + std::string(1, "xyz"[a]);
      diags.push_back({dsl::source_of(loaded, k), k, "the range's min is above its max", "write [min, max]"});
    }
  if (diags.size() != before) return;
  try {
    ik::grid_targets(grid_box(c));
  } catch (const InputError& e) {
    diags.push_back({dsl::source_of(loaded, key), key, e.diagnostics().front().message, ""});
  }
}

ik::LegTrainingSettings cache_settings(const dsl::LoadedScenario& loaded, const model::LegModel& leg) {
  const auto& c = loaded.scenario.ik.cache;
  ik::LegTrainingSettings s;
  s.box = grid_box(cache_box(c, leg.type));
  s.mmp = mmp_options(loaded.scenario.ik.mmp, leg);
  s.training.hidden = c.hidden > 0 ? c.hidden : ik::seed_hidden_size(leg.type);
  s.training.seed = c.seed;
  s.training.validation_fraction = c.validation_fraction;
  s.training.max_iterations = c.max_iterations;
  s.training.max_validation_fails = c.max_validation_fails;
  s.training.restarts = c.restarts;
  s.rom_margin = c.rom_margin.si;
  return s;
}

void check_ik_config(const dsl::LoadedScenario& loaded, const model::Model& model, const std::vector<std::string>& legs,
                     std::vector<Diagnostic>& diags) {
  const auto& ik = loaded.scenario.ik;
  for (const auto& [joint, scale] : ik.mmp.stiffness_scale) {
    bool any = false;
    for (const auto& l : legs)
      if (const auto* leg = model.find_leg(l)) any = any || leg->joint_index(joint) >= 0;
    if (!any)
      diags.push_back({dsl::source_of(loaded, "ik.mmp.stiffness_scale." + joint), "ik.mmp.stiffness_scale." + joint,
                       "no leg of this task has a joint '" + joint + "'", ""});
  }
  if (ik.method != dsl::IkMethod::Nn) return;
  for (const auto& l : legs) {
    const auto* leg = model.find_leg(l);
    if (!leg) continue;
    try {
      if (!ik.cache.train) {
        make_leg_solver(loaded, model, *leg, dsl::IkMethod::Nn);
        continue;
      }
      // With the cache a file that does not fit is fine (the run trains one); one that is
      // missing or broken is still a mistake, and the box must hold enough targets.
      load_named(loaded, *leg);
      const auto& b = cache_box(ik.cache, leg->type);
      const std::string key = "ik.cache." + leg->type;
      const std::size_t before = diags.size();
      check_grid_box(loaded, b, key, diags);
      if (diags.size() == before)
        if (const auto n = ik::grid_targets(grid_box(b)).size(); n < 50)
          diags.push_back({dsl::source_of(loaded, key), key, fmt::format("the box has only {} grid points", n), "use a larger box or a smaller spacing"});
    } catch (const InputError& e) {
      diags.insert(diags.end(), e.diagnostics().begin(), e.diagnostics().end());
    }
  }
}

ik::LegSolver make_leg_solver(const dsl::LoadedScenario& loaded, const model::Model& model, const model::LegModel& leg,
                              dsl::IkMethod method) {
  const auto& ik = loaded.scenario.ik;
  if (method == dsl::IkMethod::Mmp) return ik::LegSolver::mmp(leg, mmp_options(ik.mmp, leg));
  auto named = load_named(loaded, leg);
  if (ik.cache.train) {
    if (named && fits(model, leg, *named)) return ik::LegSolver::network(leg, std::move(*named));
    return ik::LegSolver::network(leg, network_from_cache(loaded, model, leg.type));
  }
  if (!named)
    throw InputError(dsl::source_of(loaded, "ik.method"), "ik.weights." + leg.type,
                     "leg " + leg.name + " uses IK method nn but no " + leg.type + " weights file is named",
                     "set ik.weights." + leg.type + " (trained with `blaberus ik train`), ik.cache.train: true, or ik.method: mmp");
  check_named_fits(loaded, model, leg, *named);
  return ik::LegSolver::network(leg, std::move(*named));
}

}  // namespace blaberus::assemble
