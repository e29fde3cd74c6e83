#include "pneumatics/pneumatic_model.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace blaberus::pneumatics {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

struct Compiler {
  const dsl::PneumaticsConfig& cfg;
  const model::Model& model;
  const dsl::SourceMap* sources;
  std::vector<Diagnostic> diags;

  SourceLoc loc(const std::string& path) const { return sources ? dsl::nearest_source(*sources, path) : SourceLoc{}; }
  void error(const std::string& path, std::string msg, std::string hint = {}) {
    diags.push_back({loc(path), path, std::move(msg), std::move(hint)});
  }
};

std::vector<double> rom_samples(double lo, double hi, int n) {
  std::vector<double> q;
  for (int i = 0; i < n; ++i) q.push_back(lo + (hi - lo) * i / (n - 1));
  return q;
}

}  // namespace

double PressureLine::reflex_pressure_at(double q) const {
  if (reflex_table.empty() || !(reflex_dq > 0)) return reflex_pressure_gauge;
  const double x = std::clamp((q - reflex_q0) / reflex_dq, 0.0, static_cast<double>(reflex_table.size() - 1));
  const auto i = std::min(static_cast<std::size_t>(x), reflex_table.size() - 2);
  const double f = x - static_cast<double>(i);
  return (1 - f) * reflex_table[i] + f * reflex_table[i + 1];
}

int PneumaticModel::muscle_count() const {
  int n = 0;
  for (const auto& l : lines) n += static_cast<int>(l.muscles.size());
  return n;
}

double muscle_contraction(const Muscle& m, const double* q) {
  double h = m.h_ref;
  for (const auto& s : m.spans) h += s.shortening * s.moment_arm * std::sin(s.mirror * q[s.joint] - s.reference) / m.l0;
  return h;
}

void add_muscle_torque(const Muscle& m, double tension, const double* q, double* tau) {
  // tau = -F dl/dq (virtual work), which for one lever is eq. 44: r cos(theta) F.
  for (const auto& s : m.spans)
    tau[s.joint] += s.efficiency * s.mirror * s.shortening * s.moment_arm * std::cos(s.mirror * q[s.joint] - s.reference) * tension;
}

PneumaticModel compile_pneumatics(const dsl::PneumaticsConfig& cfg, const model::Model& model,
                                  dsl::ForceModelKind force_model, const dsl::SourceMap* sources) {
  Compiler c{cfg, model, sources, {}};
  PneumaticModel pm;
  pm.force_model = force_model;
  std::vector<std::string> type_names;
  for (const auto& [name, t] : cfg.muscle_types) {
    type_names.push_back(name);
    pm.types.push_back(make_muscle_type(name, t));
    if (force_model == dsl::ForceModelKind::Sarosi && !t.sarosi)
      c.error("robot.pneumatics.muscle_types." + name, "the run uses the sarosi force model but muscle type '" + name + "' has no sarosi coefficients",
              "fit them with `blaberus pneumatics fit`");
    // The volume follows the law's pressure term (force_model.h); at the largest stretch it
    // must still be a volume, not muscle_volume()'s floor (1 % of the tube, per metre: l0 = 1).
    else if (const auto& mt = pm.types.back(); muscle_volume(mt, force_model, 1.0, -mt.max_stretch) <= 0.0101 * std::numbers::pi * mt.r0 * mt.r0)
      c.error("robot.pneumatics.muscle_types." + name,
              "the " + std::string(dsl::enum_name(force_model)) + " law's pressure term leaves muscle type '" + name +
                  "' no volume at its largest stretch",
              "check the fitted coefficients and max_stretch");
  }
  for (const auto& t : pm.types) pm.volume_curves.push_back(volume_curve(t, force_model));
  auto type_index = [&](const std::string& name) {
    auto it = std::find(type_names.begin(), type_names.end(), name);
    return it == type_names.end() ? -1 : static_cast<int>(it - type_names.begin());
  };
  pm.flow = {cfg.valves.flow_model, cfg.valves.area_flow_coefficient.si, cfg.valves.sonic_conductance.si, cfg.valves.critical_ratio};
  pm.timing = {cfg.pwm_period.si, cfg.valves.open_delay.si, cfg.valves.close_delay.si};
  pm.polytropic_exponent = cfg.polytropic_exponent;
  pm.temperature = cfg.temperature.si;
  pm.atmosphere = cfg.atmosphere_absolute.si;
  pm.reflex_tension = cfg.reflex_tension.si;
  pm.supply = {cfg.supply.kind, cfg.supply.regulator_pressure_gauge.si + pm.atmosphere, cfg.supply.regulator_conductance.si,
               cfg.supply.line_volume.si};
  if (cfg.pwm_period.si <= cfg.valves.open_delay.si)
    c.error("robot.pneumatics.pwm_period", "the PWM period is not longer than the valve opening delay", "no duty below 100 % would open a valve");

  for (const auto& [type, joints] : cfg.joints) {
    bool used = false;
    for (const auto& leg : model.legs) used = used || leg.type == type;
    if (!used) c.error("robot.pneumatics.joints." + type, "no leg of type '" + type + "'", "leg types: front, middle, rear");
    for (const auto& [jn, ja] : joints) {
      bool found = false;
      for (const auto& leg : model.legs)
        if (leg.type == type) found = found || leg.joint_index(jn) >= 0;
      if (used && !found) c.error("robot.pneumatics.joints." + type + "." + jn, "leg type '" + type + "' has no joint '" + jn + "'");
    }
  }

  for (const auto& leg : model.legs) {
    const auto tj = cfg.joints.find(leg.type);
    for (int j = 0; j < leg.dof(); ++j) {
      const int gj = leg.first_joint + j;
      const std::string jname = leg.name + "." + leg.joints[static_cast<std::size_t>(j)];
      const std::string path = "robot.pneumatics.joints." + leg.type + "." + leg.joints[static_cast<std::size_t>(j)];
      JointActuation act;
      act.name = jname;
      act.rom_min = leg.rom[static_cast<std::size_t>(j)].min;
      act.rom_max = leg.rom[static_cast<std::size_t>(j)].max;
      const dsl::JointActuationConfig* ja = nullptr;
      if (tj != cfg.joints.end()) {
        auto it = tj->second.find(leg.joints[static_cast<std::size_t>(j)]);
        if (it != tj->second.end()) ja = &it->second;
      }
      if (!ja) {
        if (leg.side == dsl::Side::Right)  // say it once per leg type
          c.error("robot.pneumatics.joints." + leg.type, "no actuation for joint '" + leg.joints[static_cast<std::size_t>(j)] + "' of the " + leg.type + " legs",
                  "every joint needs a flexor and an extensor line");
        pm.joints.push_back(act);
        for (const char* role : {".flexor", ".extensor"}) {
          PressureLine empty;
          empty.name = jname + role;
          empty.joint = gj;
          pm.lines.push_back(std::move(empty));
        }
        continue;
      }
      const double mirror = leg.mirror_sign[static_cast<std::size_t>(j)];
      const double flex = ja->flexion == dsl::Flexion::Positive ? 1.0 : -1.0;
      act.flexion = flex * mirror;
      pm.joints.push_back(act);
      for (int role = 0; role < 2; ++role) {
        const auto& lc = role == 0 ? ja->flexor : ja->extensor;
        const std::string lpath = path + (role == 0 ? ".flexor" : ".extensor");
        PressureLine line;
        line.name = jname + (role == 0 ? ".flexor" : ".extensor");
        line.joint = gj;
        line.dead_volume = lc.tube_volume.si;
        if (lc.muscles.empty()) c.error(lpath + ".muscles", "a pressure line needs at least one muscle");
        for (std::size_t k = 0; k < lc.muscles.size(); ++k) {
          const auto& mc = lc.muscles[k];
          const std::string mpath = fmt::format("{}.muscles[{}]", lpath, k);
          Muscle m;
          m.type = type_index(mc.type);
          if (m.type < 0) {
            c.error(mpath + ".type", "unknown muscle type '" + mc.type + "'", "types: " + fmt::format("{}", fmt::join(type_names, ", ")));
            continue;
          }
          m.l0 = mc.nominal_length.si;
          m.h_ref = mc.contraction_at_reference;
          const double arm = mc.moment_arm ? mc.moment_arm->si : lc.moment_arm ? lc.moment_arm->si : ja->moment_arm.si;
          if (!(arm > 0))
            c.error(mpath, "the muscle has no moment arm", "give the joint's moment_arm (both lines), the line's, or the muscle's");
          m.spans.push_back({gj, arm * cfg.moment_arm_scale, ja->reference_angle.si, role == 0 ? flex : -flex, mirror, ja->efficiency});
          for (std::size_t s = 0; s < mc.also_spans.size(); ++s) {
            const auto& sc = mc.also_spans[s];
            const int sj = leg.joint_index(sc.joint);
            if (sj < 0 || sj == j) {
              c.error(fmt::format("{}.also_spans[{}].joint", mpath, s),
                      sj < 0 ? "leg type '" + leg.type + "' has no joint '" + sc.joint + "'" : "the muscle already spans its own joint");
              continue;
            }
            double eff = 1.0;
            if (tj != cfg.joints.end())
              if (auto it = tj->second.find(sc.joint); it != tj->second.end()) eff = it->second.efficiency;
            m.spans.push_back({leg.first_joint + sj, sc.moment_arm.si * cfg.moment_arm_scale, sc.reference_angle.si,
                               sc.shortens_with == dsl::Flexion::Positive ? 1.0 : -1.0, static_cast<double>(leg.mirror_sign[static_cast<std::size_t>(sj)]), eff});
          }
          line.dead_volume += pm.types[static_cast<std::size_t>(m.type)].fitting_volume;
          line.muscles.push_back(std::move(m));
        }
        if (ja->reflex_pressure_gauge) line.reflex_pressure_gauge = ja->reflex_pressure_gauge->si;
        else line.reflex_pressure_gauge = -1;  // computed below
        pm.lines.push_back(std::move(line));
      }
    }
  }
  if (!c.diags.empty()) throw InputError(std::move(c.diags));

  // Offline, over each joint's ROM (the other joints at their mid range): where a muscle would
  // have to contract or stretch beyond its limits, and the reflex pressure that keeps every
  // muscle of a line at reflex_tension.
  std::vector<double> mid;
  for (const auto& j : pm.joints) mid.push_back(0.5 * (j.rom_min + j.rom_max));
  const double supply_gauge = pm.supply.regulator_absolute - pm.atmosphere;
  for (int j = 0; j < pm.joint_count(); ++j) {
    const auto& act = pm.joints[static_cast<std::size_t>(j)];
    const auto qs = rom_samples(act.rom_min, act.rom_max, 81);
    double reach_lo = std::numeric_limits<double>::infinity(), reach_hi = -reach_lo;
    std::string why;
    std::vector<double> q = mid;
    std::vector<std::vector<double>> reflex(2, std::vector<double>(qs.size(), 0.0));
    for (std::size_t k = 0; k < qs.size(); ++k) {
      const double qj = qs[k];
      q[static_cast<std::size_t>(j)] = qj;
      bool ok = true;
      for (int role = 0; role < 2; ++role) {
        const auto& line = pm.lines[static_cast<std::size_t>(2 * j + role)];
        for (const auto& m : line.muscles) {
          const auto& t = pm.types[static_cast<std::size_t>(m.type)];
          const double h = muscle_contraction(m, q.data());
          if (h > t.max_contraction + 1e-12) {
            ok = false;
            why = fmt::format("the {} would need {:.1f} % contraction at {:.1f} deg (its limit is {:.1f} %)", role == 0 ? "flexor" : "extensor",
                              100 * h, qj * kDeg, 100 * t.max_contraction);
          } else if (h < -t.max_stretch - 1e-12) {
            ok = false;
            why = fmt::format("the {} would be stretched {:.1f} % at {:.1f} deg (its limit is {:.1f} %)", role == 0 ? "flexor" : "extensor",
                              -100 * h, qj * kDeg, 100 * t.max_stretch);
          } else {
            auto& p = reflex[static_cast<std::size_t>(role)][k];
            p = std::max(p, pressure_for_tension(t, force_model, pm.reflex_tension, h));
          }
        }
      }
      if (ok) {
        reach_lo = std::min(reach_lo, qj);
        reach_hi = std::max(reach_hi, qj);
      }
    }
    if (!why.empty()) {
      pm.reach_warnings.push_back(
          std::isfinite(reach_lo)
              ? fmt::format("joint {}: its muscles reach only {:.1f}..{:.1f} deg of the ROM {:.1f}..{:.1f} deg ({})", act.name, reach_lo * kDeg,
                            reach_hi * kDeg, act.rom_min * kDeg, act.rom_max * kDeg, why)
              : fmt::format("joint {}: its muscles reach no part of the ROM {:.1f}..{:.1f} deg ({})", act.name, act.rom_min * kDeg,
                            act.rom_max * kDeg, why));
    }
    for (int role = 0; role < 2; ++role) {
      auto& line = pm.lines[static_cast<std::size_t>(2 * j + role)];
      if (line.reflex_pressure_gauge >= 0) continue;
      auto& table = reflex[static_cast<std::size_t>(role)];
      const double worst = *std::max_element(table.begin(), table.end());
      if (worst > supply_gauge)
        pm.reach_warnings.push_back(fmt::format("line {}: the tensioning reflex would need up to {:.0f} kPa (gauge), more than the supply; capped",
                                                line.name, worst / 1e3));
      for (auto& p : table) p = std::min(p, supply_gauge);
      line.reflex_pressure_gauge = std::min(worst, supply_gauge);
      line.reflex_table = std::move(table);
      line.reflex_q0 = qs.front();
      line.reflex_dq = (qs.back() - qs.front()) / static_cast<double>(qs.size() - 1);
    }
  }
  return pm;
}

}  // namespace blaberus::pneumatics
