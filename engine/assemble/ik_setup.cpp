#include "assemble/ik_setup.h"

#include <fmt/format.h>

#include <system_error>

#include "common/errors.h"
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
      make_leg_solver(loaded, model, *leg, dsl::IkMethod::Nn);
    } catch (const InputError& e) {
      diags.insert(diags.end(), e.diagnostics().begin(), e.diagnostics().end());
    }
  }
}

ik::LegSolver make_leg_solver(const dsl::LoadedScenario& loaded, const model::Model& model, const model::LegModel& leg,
                              dsl::IkMethod method) {
  const auto& ik = loaded.scenario.ik;
  if (method == dsl::IkMethod::Mmp) return ik::LegSolver::mmp(leg, mmp_options(ik.mmp, leg));
  const std::string& file = leg.type == "front" ? ik.weights.front : leg.type == "middle" ? ik.weights.middle : ik.weights.rear;
  const std::string key = "ik.weights." + leg.type;
  if (file.empty())
    throw InputError(dsl::source_of(loaded, "ik.method"), key, "leg " + leg.name + " uses IK method nn but no " + leg.type + " weights file is named",
                     "set ik.weights." + leg.type + " (trained with `blaberus ik train`) or use ik.method: mmp");
  const auto path = dsl::path_from_key(loaded, key, file);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(dsl::source_of(loaded, key), key, "weights file '" + file + "' not found", "looked for " + path.string());
  // Problems inside the weights file are reported at the file, after one line at the scenario
  // key that named it.
  auto at_key = [&](const InputError& e, const std::string& what) {
    std::vector<Diagnostic> d{{dsl::source_of(loaded, key), key, "weights file '" + file + "' " + what, ""}};
    d.insert(d.end(), e.diagnostics().begin(), e.diagnostics().end());
    return InputError(std::move(d));
  };
  ik::NetworkWeights w;
  try {
    w = ik::load_weights(path);
  } catch (const InputError& e) {
    throw at_key(e, "is not a valid weights file");
  }
  try {
    ik::check_fits(w, leg, model, path.string());
  } catch (const InputError& e) {
    throw at_key(e, "does not fit leg " + leg.name);
  }
  return ik::LegSolver::network(leg, std::move(w));
}

}  // namespace blaberus::assemble
