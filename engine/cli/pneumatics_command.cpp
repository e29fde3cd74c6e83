// blaberus pneumatics fit: fit the muscle force models to a measured force map and report the
// in-sample and leave-one-pressure-out errors, with the robot-file lines to paste.
#include <fmt/format.h>


#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/cli_values.h"
#include "cli/commands.h"
#include "dsl/scenario.h"
#include "pneumatics/force_map.h"

namespace blaberus::cli {
namespace {

struct FitArgs {
  std::string data = shipped_file("scenarios/data/festo_dmsp20_force_map.csv");
  std::string robot = shipped_robot_file();
  std::string muscle_type = "dmsp20";
  std::string nominal_length = "300 mm";
  std::string model = "all";
  bool json = false;
};

double parse_length(const std::string& text) {
  dsl::Node n;
  n.kind = dsl::Node::Kind::Scalar;
  n.scalar = text;
  n.loc = SourceLoc{"--nominal-length", 0, 0};
  dsl::ParseContext ctx;
  dsl::Length l;
  dsl::read_value(n, l, "nominal_length", ctx, {.min = "1 mm"});
  if (!ctx.diags.empty()) throw InputError(std::move(ctx.diags));
  return l.si;
}

void fit(const FitArgs& a) {
  const auto robot = dsl::load_robot(a.robot);
  if (!robot.pneumatics) throw InputError(SourceLoc{a.robot, 0, 0}, "pneumatics", "the robot file has no pneumatics section");
  const auto it = robot.pneumatics->muscle_types.find(a.muscle_type);
  if (it == robot.pneumatics->muscle_types.end())
    throw InputError(SourceLoc{a.robot, 0, 0}, "pneumatics.muscle_types", "no muscle type '" + a.muscle_type + "'");
  const auto start = pneumatics::make_muscle_type(a.muscle_type, it->second);
  const auto map = pneumatics::read_force_map(a.data, parse_length(a.nominal_length));
  std::vector<dsl::ForceModelKind> kinds;
  if (a.model == "all" || a.model == "tondu_lopez") kinds.push_back(dsl::ForceModelKind::TonduLopez);
  if (a.model == "all" || a.model == "sarosi") kinds.push_back(dsl::ForceModelKind::Sarosi);
  if (kinds.empty()) throw InputError(SourceLoc{"--model", 0, 0}, "model", "unknown model '" + a.model + "'", "tondu_lopez | sarosi | all");

  nlohmann::ordered_json out;
  out["data"] = a.data;
  out["points"] = map.points.size();
  out["pressures_kPa_gauge"] = nlohmann::json::array();
  for (double p : map.pressures()) out["pressures_kPa_gauge"].push_back(p / 1e3);
  std::string text = fmt::format("force map {}: {} points at {} pressures; nominal length {:g} mm; muscle type '{}' limits: stretch {:g} %, contraction {:g} %\n",
                                 a.data, map.points.size(), map.pressures().size(), map.nominal_length * 1e3, a.muscle_type,
                                 100 * start.max_stretch, 100 * start.max_contraction);
  std::string yaml;
  for (const auto kind : kinds) {
    const auto r = pneumatics::fit_force_model(map, start, kind);
    nlohmann::ordered_json j;
    j["rmse_in_sample_N"] = r.rmse_in_sample;
    j["rmse_leave_one_pressure_out_N"] = r.rmse_cross;
    j["rmse_by_left_out_pressure_N"] = r.cross_by_pressure;
    j["solver"] = r.solver_status;
    const auto& m = r.fitted;
    if (kind == dsl::ForceModelKind::TonduLopez) {
      j["params"] = {{"a", m.a}, {"b", m.b}};
      yaml += fmt::format("      a: {:.6g}\n      b: {:.6g}\n", m.a, m.b);
    } else {
      const auto& s = m.sarosi;
      j["params"] = {{"a_m2", s.a}, {"b_N", s.b}, {"c", s.c}, {"d_m2", s.d}, {"e_m2", s.e}, {"f_N", s.f}, {"min_contraction", s.h_min}};
      yaml += fmt::format("      sarosi: {{a: {:.6g} m^2, b: {:.6g} N, c: {:.6g}, d: {:.6g} m^2, e: {:.6g} m^2, f: {:.6g} N, min_contraction: {:.6g}}}\n", s.a,
                          s.b, s.c, s.d, s.e, s.f, s.h_min);
    }
    out[dsl::enum_name(kind)] = j;
    text += fmt::format("{:12s} in-sample RMSE {:7.2f} N   leave-one-pressure-out RMSE {:7.2f} N   ({})\n", dsl::enum_name(kind), r.rmse_in_sample,
                        r.rmse_cross, r.solver_status);
    std::string per;
    const auto ps = map.pressures();
    for (std::size_t i = 0; i < ps.size(); ++i) per += fmt::format(" {:g} kPa: {:.1f} N;", ps[i] / 1e3, r.cross_by_pressure[i]);
    text += "             left-out RMSE by pressure:" + per + "\n";
  }
  if (a.json) {
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << text << "\nrobot file (pneumatics.muscle_types." << a.muscle_type << "):\n" << yaml;
  }
}

}  // namespace

void add_pneumatics_command(CLI::App& app) {
  auto* p = app.add_subcommand("pneumatics", "Pneumatic actuation tools");
  p->require_subcommand(1);
  auto args = std::make_shared<FitArgs>();
  auto* f = p->add_subcommand("fit", "Fit the muscle force models to a measured force map (CSV) and report in-sample and\n"
                                     "leave-one-pressure-out RMSE.\n"
                                     "Example: blaberus pneumatics fit --data scenarios/data/festo_dmsp20_force_map.csv");
  f->add_option("--data", args->data, "force map CSV: pressure_kPa (gauge), length_mm, force_N")->capture_default_str()->check(CLI::ExistingFile);
  f->add_option("--robot", args->robot, "robot file whose muscle type gives r0, alpha0 and the stroke limits")->capture_default_str()->check(CLI::ExistingFile);
  f->add_option("--muscle-type", args->muscle_type, "muscle type in the robot file")->capture_default_str();
  f->add_option("--nominal-length", args->nominal_length, "rest length of the measured muscle")->capture_default_str();
  f->add_option("--model", args->model, "tondu_lopez | sarosi | all")->capture_default_str();
  f->add_flag("--json", args->json, "print JSON");
  f->callback([args] { fit(*args); });
}

}  // namespace blaberus::cli
