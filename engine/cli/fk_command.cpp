// blaberus fk: forward kinematics of one leg at given joint angles.
#include <fmt/format.h>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/cli_values.h"
#include "cli/commands.h"
#include "common/text.h"
#include "dsl/scenario.h"
#include "kinematics/forward.h"
#include "model/angle_convention.h"

namespace blaberus::cli {
namespace {

struct FkArgs {
  std::string robot = shipped_robot_file();
  std::string leg = "RF";
  std::string angles;
  std::string convention = "engine";
  std::string angles_out;  // also print the angles in this convention
  std::vector<std::string> sets;
  bool json = false;
};

// "gamma=-30deg beta=-50deg ...": every joint of the leg, each once, with a unit.
std::vector<double> parse_angles(const model::LegModel& leg, const std::string& text) {
  std::vector<double> q(static_cast<std::size_t>(leg.dof()), 0.0);
  std::vector<bool> seen(q.size(), false);
  std::vector<Diagnostic> diags;
  const SourceLoc loc{"--angles", 0, 0};
  for (const auto& raw : split(text, ' ')) {
    const std::string item = trim(raw);
    if (item.empty()) continue;
    const auto eq = item.find('=');
    if (eq == std::string::npos) {
      diags.push_back({loc, item, "expected joint=angle, e.g. gamma=-30deg", ""});
      continue;
    }
    const std::string name = item.substr(0, eq);
    const int j = leg.joint_index(name);
    if (j < 0) {
      diags.push_back({loc, name, "leg " + leg.name + " has no joint '" + name + "'",
                       "its joints: " + fmt::format("{}", fmt::join(leg.joints, ", "))});
      continue;
    }
    dsl::Angle a;
    if (!read_cli_quantity(item.substr(eq + 1), loc, name, a, diags)) continue;
    q[static_cast<std::size_t>(j)] = a.si;
    seen[static_cast<std::size_t>(j)] = true;
  }
  for (std::size_t j = 0; j < q.size(); ++j)
    if (!seen[j]) diags.push_back({loc, leg.joints[j], "no angle given for joint " + leg.joints[j], ""});
  if (!diags.empty()) throw InputError(std::move(diags));
  return q;
}

void run_fk(const FkArgs& a) {
  const auto robot = load_robot_args(a.robot, a.sets);
  const auto& m = robot.model;
  const auto& leg = m.leg(a.leg);
  auto read_convention = [](const std::string& text, const char* option) {
    dsl::Node conv;
    conv.kind = dsl::Node::Kind::Scalar;
    conv.scalar = text;
    conv.loc = {option, 0, 0};
    dsl::ParseContext ctx;
    model::AngleConvention c{};
    dsl::read_value(conv, c, "convention", ctx, {});
    if (!ctx.diags.empty()) throw InputError(std::move(ctx.diags));
    return c;
  };
  const auto c = read_convention(a.convention, "--convention");
  const auto out_c = read_convention(a.angles_out.empty() ? a.convention : a.angles_out, "--angles-out");
  const auto q_in = parse_angles(leg, a.angles);
  const auto q = model::to_engine(leg, q_in, c);
  const auto q_out = model::from_engine(leg, q, out_c);
  const auto pose = kinematics::forward_kinematics(leg, q);
  constexpr double kIn = 0.0254;
  if (a.json) {
    nlohmann::json j;
    j["robot"] = m.name;
    j["leg"] = leg.name;
    j["model_fingerprint"] = m.fingerprint;
    j["convention"] = a.convention;
    for (std::size_t i = 0; i < q.size(); ++i) {
      j["angles_rad"][leg.joints[i]] = q_in[i];
      j["engine_angles_rad"][leg.joints[i]] = q[i];
      if (!a.angles_out.empty()) j["angles_out_rad"][leg.joints[i]] = q_out[i];
    }
    if (!a.angles_out.empty()) j["angles_out_convention"] = a.angles_out;
    for (int i = 0; i < kinematics::LegPose::kPoints; ++i) {
      const auto& p = pose.bc_frame[i];
      const auto& b = pose.body_frame[i];
      j["points"][kinematics::LegPose::kPointNames[i]] = {
          {"bc_frame_m", {p.x(), p.y(), p.z()}}, {"bc_frame_in", {p.x() / kIn, p.y() / kIn, p.z() / kIn}},
          {"body_frame_m", {b.x(), b.y(), b.z()}}};
    }
    std::cout << j.dump(2) << "\n";
    return;
  }
  fmt::print("{} leg {} (model {}), angles in the {} convention\n", m.name, leg.name, m.fingerprint, a.convention);
  if (!a.angles_out.empty()) {
    std::string text;
    for (std::size_t i = 0; i < q_out.size(); ++i) text += fmt::format("{}{}={:.4f}deg", i ? " " : "", leg.joints[i], q_out[i] * 180.0 / M_PI);
    fmt::print("angles in the {} convention: {}\n", a.angles_out, text);
  }
  const auto& f = pose.foot();
  fmt::print("foot (BC frame): x {:+.4f} in  y {:+.4f} in  z {:+.4f} in   ({:+.5f}, {:+.5f}, {:+.5f}) m\n",
             f.x() / kIn, f.y() / kIn, f.z() / kIn, f.x(), f.y(), f.z());
  fmt::print("{:<12} {:>28}   {:>28}\n", "point", "BC frame [in]", "body frame [in]");
  for (int i = 0; i < kinematics::LegPose::kPoints; ++i) {
    const auto& p = pose.bc_frame[i];
    const auto& b = pose.body_frame[i];
    fmt::print("{:<12} {:+8.4f} {:+8.4f} {:+8.4f}   {:+8.4f} {:+8.4f} {:+8.4f}\n", kinematics::LegPose::kPointNames[i],
               p.x() / kIn, p.y() / kIn, p.z() / kIn, b.x() / kIn, b.y() / kIn, b.z() / kIn);
  }
}

}  // namespace

void add_fk_command(CLI::App& app) {
  auto args = std::make_shared<FkArgs>();
  auto* c = app.add_subcommand("fk", "Forward kinematics of one leg: foot and joint positions.\n"
                                     "Example: blaberus fk --robot scenarios/robots/robot5.yaml --leg RF \\\n"
                                     "           --angles \"gamma=-30deg beta=-50deg alpha=30deg cf=10deg ft=0deg\"");
  c->add_option("--robot", args->robot, "robot file")->capture_default_str()->check(CLI::ExistingFile);
  c->add_option("--leg", args->leg, "leg: RF, RM, RR, LF, LM, LR")->capture_default_str();
  c->add_option("--angles", args->angles, "every joint of the leg as name=angle with a unit")->required();
  c->add_option("--convention", args->convention, "convention of --angles: engine | appendix | yobotics | cockroach")
      ->capture_default_str();
  c->add_option("--angles-out", args->angles_out, "also print the angles in this convention (e.g. cockroach: the seed's equation 46)");
  c->add_option("--set", args->sets, "override a robot key, e.g. robot.legs.front.coxa_inclination=0deg");
  c->add_flag("--json", args->json, "print JSON for scripts");
  c->callback([args] { run_fk(*args); });
}

}  // namespace blaberus::cli
