// blaberus ik: solve one foot target (ik solve) and train a leg type's network (ik train).
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/cli_values.h"
#include "cli/commands.h"
#include "common/atomic_file.h"
#include "common/text.h"
#include "dsl/scenario.h"
#include "ik/leg_solver.h"
#include "kinematics/forward.h"
#include "tasks/task.h"

namespace blaberus::cli {
namespace {

constexpr double kIn = 0.0254;

struct SolveArgs {
  std::string robot = shipped_robot_file();
  std::string leg = "RF";
  std::string target;
  std::string method = "mmp";
  std::string weights;
  std::string rom;
  std::vector<std::string> sets;
  bool json = false;
};

// "x=0in y=-10in z=-8.8125in": all three coordinates, each once, with a length unit.
Eigen::Vector3d parse_target(const std::string& text) {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  std::array<bool, 3> seen{};
  std::vector<Diagnostic> diags;
  const SourceLoc loc{"--target", 0, 0};
  std::string spaced = text;
  for (char& ch : spaced)
    if (ch == ',') ch = ' ';
  for (const auto& raw : split(spaced, ' ')) {
    const std::string item = trim(raw);
    if (item.empty()) continue;
    const auto eq = item.find('=');
    const std::string axis = eq == std::string::npos ? "" : item.substr(0, eq);
    if (axis != "x" && axis != "y" && axis != "z") {
      diags.push_back({loc, item, "expected x=, y= or z= with a length, e.g. x=0in", ""});
      continue;
    }
    dsl::Length v;
    if (!read_cli_quantity(item.substr(eq + 1), loc, axis, v, diags)) continue;
    const int a = axis[0] - 'x';
    p(a) = v.si;
    seen[static_cast<std::size_t>(a)] = true;
  }
  for (int a = 0; a < 3; ++a)
    if (!seen[static_cast<std::size_t>(a)]) diags.push_back({loc, std::string(1, "xyz"[a]), std::string("no ") + "xyz"[a] + " given", "e.g. --target \"x=0in y=-10in z=-8.8125in\""});
  if (!diags.empty()) throw InputError(std::move(diags));
  return p;
}

void run_solve(const SolveArgs& a) {
  const auto robot = load_robot_args(a.robot, a.sets, a.rom);
  const auto& m = robot.model;
  const auto& leg = m.leg(a.leg);
  const Eigen::Vector3d target = parse_target(a.target);
  if (a.method != "mmp" && a.method != "nn")
    throw InputError(SourceLoc{"--method", 0, 0}, "method", "unknown IK method '" + a.method + "'", "use mmp or nn");
  ik::IkResult r;
  std::string weights_note;
  if (a.method == "mmp") {
    r = ik::solve_ik_mmp(leg, target);
  } else {
    if (a.weights.empty()) throw InputError(SourceLoc{"--weights", 0, 0}, "weights", "--method nn needs --weights FILE", "");
    auto w = ik::load_weights(a.weights);
    ik::check_fits(w, leg, m, a.weights);
    weights_note = a.weights;
    ik::NetworkIk net(leg, std::move(w));
    r.q = net.solve(target);
    r.foot = kinematics::foot_position(leg, ik::as_span(r.q));
    r.error = (r.foot - target).norm();
    const auto [worst, excess] = ik::rom_violation(leg, ik::as_span(r.q));
    r.worst_joint = worst;
    r.rom_excess = excess;
    r.status = worst >= 0 ? ik::IkStatus::OutOfRom : ik::IkStatus::Ok;  // the network's own answer, checked by FK below
  }
  const std::string worst = r.worst_joint >= 0 ? leg.joints[static_cast<std::size_t>(r.worst_joint)] : "";
  if (a.json) {
    nlohmann::ordered_json j;
    j["robot"] = m.name;
    j["leg"] = leg.name;
    j["model_fingerprint"] = m.fingerprint;
    j["rom_set"] = m.rom_set;
    j["method"] = a.method;
    if (!weights_note.empty()) j["weights"] = weights_note;
    j["status"] = ik::status_name(r.status);
    j["target_m"] = {target.x(), target.y(), target.z()};
    j["foot_m"] = {r.foot.x(), r.foot.y(), r.foot.z()};
    j["foot_in"] = {r.foot.x() / kIn, r.foot.y() / kIn, r.foot.z() / kIn};
    j["error_m"] = r.error;
    for (int i = 0; i < leg.dof(); ++i) j["angles_rad"][leg.joints[static_cast<std::size_t>(i)]] = r.q(i);
    for (int i = 0; i < leg.dof(); ++i) j["angles_deg"][leg.joints[static_cast<std::size_t>(i)]] = r.q(i) * 180 / M_PI;
    j["rom_excess_deg"] = r.rom_excess * 180 / M_PI;
    j["worst_joint"] = worst.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(worst);
    std::cout << j.dump(2) << "\n";
  } else {
    fmt::print("{} leg {} (model {}, ROM set {}), method {}\n", m.name, leg.name, m.fingerprint, m.rom_set, a.method);
    fmt::print("status: {}{}\n", ik::status_name(r.status),
               worst.empty() ? "" : fmt::format(" ({} is {:.3f} deg outside its ROM)", worst, r.rom_excess * 180 / M_PI));
    fmt::print("angles (engine convention):");
    for (int i = 0; i < leg.dof(); ++i) fmt::print(" {}={:.4f}deg", leg.joints[static_cast<std::size_t>(i)], r.q(i) * 180 / M_PI);
    fmt::print("\nFK of the result: x {:+.6f} in  y {:+.6f} in  z {:+.6f} in   (error {:.3g} in)\n", r.foot.x() / kIn,
               r.foot.y() / kIn, r.foot.z() / kIn, r.error / kIn);
  }
  // A target the leg cannot reach is an answer, not a failure of the command; scripts read the status.
}

struct TrainArgs {
  RunArgs run;
  bool no_install = false;
};

void run_train(const TrainArgs& a) {
  std::vector<dsl::Override> overrides;
  for (const auto& s : a.run.sets) overrides.push_back(dsl::parse_override(s));
  const auto loaded = dsl::load_scenario(a.run.scenario, overrides);
  if (loaded.scenario.task != dsl::TaskKind::IkTrain)
    throw InputError(SourceLoc{loaded.file.string(), 0, 0}, "task", "`blaberus ik train` runs ik_train scenarios; this one's task is another",
                     "run it with `blaberus run`");
  const auto dir = run_scenario(a.run);
  if (a.no_install) return;
  const auto dest = tasks::ik_train_install_path(loaded);
  std::ifstream in(dir / "weights.json", std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  std::filesystem::create_directories(dest.parent_path());
  write_file_atomic(dest, ss.str());
  if (!a.run.quiet) fmt::print("weights installed: {}\n", dest.string());
}

}  // namespace

void add_ik_command(CLI::App& app) {
  auto* ik = app.add_subcommand("ik", "Inverse kinematics: solve a foot target, train a leg type's network.");
  ik->require_subcommand(1);

  auto s = std::make_shared<SolveArgs>();
  auto* solve = ik->add_subcommand("solve", "Joint angles for a foot target (BC frame), their status and FK.\n"
                                            "Example: blaberus ik solve --leg RF --target \"x=0in y=-10in z=-8.8125in\" --json");
  solve->add_option("--robot", s->robot, "robot file")->capture_default_str()->check(CLI::ExistingFile);
  solve->add_option("--leg", s->leg, "leg: RF, RM, RR, LF, LM, LR")->capture_default_str();
  solve->add_option("--target", s->target, "foot target in the leg's BC frame, e.g. \"x=0in y=-10in z=-8.8125in\"")->required();
  solve->add_option("--method", s->method, "mmp (exact) or nn (a trained network, needs --weights)")->capture_default_str();
  solve->add_option("--weights", s->weights, "network weights file for --method nn");
  solve->add_option("--rom", s->rom, "ROM set (default: the robot's default_rom)");
  solve->add_option("--set", s->sets, "override a robot key");
  solve->add_flag("--json", s->json, "print JSON for scripts");
  solve->callback([s] { run_solve(*s); });

  auto t = std::make_shared<TrainArgs>();
  auto* train = ik->add_subcommand("train", "Run an ik_train scenario and install its weights where the scenario's weights_out says.\n"
                                            "Example: blaberus ik train scenarios/ik_train_front.yaml");
  train->add_option("scenario", t->run.scenario, "ik_train scenario file")->required()->check(CLI::ExistingFile);
  train->add_option("--out", t->run.out, "write the run into exactly this folder");
  train->add_option("--output-root", t->run.output_root, "where new run folders are made")->capture_default_str();
  train->add_option("--set", t->run.sets, "override a key: --set key.path=value (repeatable)");
  train->add_flag("--no-install", t->no_install, "keep the weights in the run folder only");
  train->add_flag("--quiet", t->run.quiet, "print nothing on success");
  train->callback([t] { run_train(*t); });
}

}  // namespace blaberus::cli
