#include "analysis/walking_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace blaberus::analysis {
namespace {

using json = nlohmann::json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const json* at_path(const json& j, std::initializer_list<const char*> path) {
  const json* p = &j;
  for (const char* k : path) {
    if (!p->is_object() || !p->contains(k)) return nullptr;
    p = &(*p)[k];
  }
  return p;
}

double value_of(const json& j, std::initializer_list<const char*> path) {
  const json* p = at_path(j, path);
  if (!p) return kNaN;
  if (p->is_boolean()) return p->get<bool>() ? 1.0 : 0.0;
  return p->is_number() ? p->get<double>() : kNaN;
}

std::string text_of(const json* p) { return p && p->is_string() ? p->get<std::string>() : std::string{}; }

// The metrics tree says why a value is null next to it: "<leaf>_reason", the section's own
// "reason", or a named key of the section.
std::string why_of(const json& m, const char* section, const char* leaf, const char* other = nullptr) {
  const json* s = at_path(m, {section});
  if (!s) return fmt::format("the run has no {} section", section);
  for (const std::string& key : {std::string(leaf) + "_reason", std::string(other ? other : ""), std::string("reason")})
    if (!key.empty())
      if (auto t = text_of(at_path(*s, {key.c_str()})); !t.empty()) return t;
  return {};
}

record::Metric row(const json& m, std::string name, const char* section, const char* leaf, std::string unit, std::string seed = {},
                   double scale = 1.0, const char* other_reason = nullptr) {
  record::Metric r{std::move(name), scale * value_of(m, {section, leaf}), std::move(unit), std::move(seed)};
  if (std::isnan(r.value)) r.why = why_of(m, section, leaf, other_reason);
  return r;
}

bool is_leg_joint_key(const std::string& key) { return key.find('.') != std::string::npos; }

}  // namespace

WalkingRunKind walking_run_kind(const json& m) {
  return {text_of(at_path(m, {"run", "mode"})), text_of(at_path(m, {"run", "gait"}))};
}

std::vector<record::Metric> walking_report_metrics(const json& m, bool per_joint) {
  const auto kind = walking_run_kind(m);
  const bool held = kind.mode == "air";  // the body is fixed in the air: no body motion to report
  // Chapter 7.3's simulated ground walking, one number per gait; fig. 65's bounce likewise.
  const bool like_seed = kind.mode == "ground";
  const std::string speed_seed = !like_seed ? ""
                                 : kind.gait == "tripod" ? "7.32 (ch. 7.3, tripod on the ground)"
                                 : kind.gait == "cruse"  ? "6.47 (ch. 7.3, Cruse on the ground)"
                                                         : "";
  std::vector<record::Metric> out;
  if (!held) {
    out.push_back(row(m, "forward velocity", "forward_velocity", "in_per_s", "in/s", speed_seed));
    out.push_back(row(m, "forward velocity (SI)", "forward_velocity", "m_per_s", "m/s"));
    if (at_path(m, {"forward_velocity", "ground_over_stroke"})) {
      out.push_back(row(m, "stroke speed of the gait", "forward_velocity", "stroke_speed_in_per_s", "in/s"));
      out.push_back(row(m, "ground speed / stroke speed", "forward_velocity", "ground_over_stroke", "%", "", 100.0));
    }
    if (at_path(m, {"forward_velocity", "ground_over_feet"})) {
      out.push_back(row(m, "stance feet speed in the body frame", "forward_velocity", "stance_feet_speed_in_per_s", "in/s"));
      out.push_back(row(m, "stance feet speed / stroke speed", "forward_velocity", "feet_over_stroke", "%", "", 100.0));
      out.push_back(row(m, "ground speed / stance feet speed", "forward_velocity", "ground_over_feet", "%", "", 100.0));
    }
  }
  out.push_back(row(m, "whole cycles used", "window", "cycles", "cycles", "", 1.0, "cycles_reason"));
  if (!held) {
    // Fig. 65's 12 % "of body height" names no height; the README argues for the centre of mass's
    // 12.5 in above the feet (the height a cockroach's bounce is measured against) and puts the
    // seed's number beside that row only.
    out.push_back(row(m, "body bounce peak-to-peak", "body_motion", "peak_to_peak_in", "in"));
    out.push_back(row(m, "body bounce / seed COM height above the feet (12.5 in)", "body_motion", "fraction_of_seed_com_height", "%",
                      like_seed ? "12 (fig. 65, ground; cockroach 10)" : "", 100.0));
    out.push_back(row(m, "body bounce / seed standing height (18 in)", "body_motion", "fraction_of_seed_standing_height", "%", "", 100.0));
    out.push_back(row(m, "body bounce / body thickness", "body_motion", "fraction_of_body_height", "%", "", 100.0));
    out.push_back(row(m, "body bounce / our standing height", "body_motion", "fraction_of_standing_height", "%", "", 100.0));
    for (const char* a : {"roll", "pitch", "yaw"}) {
      const std::string leaf = std::string(a) + "_mean_cycle_range_deg";
      out.push_back(row(m, fmt::format("{} range per cycle", a), "body_motion", leaf.c_str(), "deg", "", 1.0, "rotation_reason"));
    }
    out.push_back(row(m, "min body height", "stability", "min_body_height_in", "in"));
    out.push_back(row(m, "max |roll|", "stability", "max_abs_roll_deg", "deg"));
    out.push_back(row(m, "max |pitch|", "stability", "max_abs_pitch_deg", "deg"));
    out.push_back(row(m, "fell", "stability", "fell", ""));
    record::Metric fell_at = row(m, "fell at", "stability", "fell_at_s", "s");
    if (std::isnan(fell_at.value) && value_of(m, {"stability", "fell"}) == 0.0) fell_at.why = "the robot did not fall";
    out.push_back(fell_at);
  }
  // Where the weight sits (the start pose, body level): seed ch. 1 puts the centre of mass over
  // the rear BC joints, 3.6875 in above the BC joints (3.5.1). Not in the air: nothing stands.
  if (const json* b = at_path(m, {"balance"}); !held && b && b->contains("robot_com_body_in")) {
    out.push_back({"robot centre of mass ahead of the rear BC joints", value_of(*b, {"com_ahead_of_rear_bc_in"}), "in", "0 (ch. 1: over the rear BC joints)"});
    out.push_back({"robot centre of mass above the BC joints", (*b)["robot_com_body_in"][2].get<double>(), "in", "3.6875 (3.5.1)"});
    for (const auto& t : (*b)["tripod_stability_margins"])
      out.push_back({"static stability margin, tripod " + t["legs"].get<std::string>(), t["margin_in"].get<double>(), "in", ""});
    // Seed 9.5.3 (figures 108-109): standing on six feet, the margin and the summed joint torque.
    out.push_back({"static stability margin, six feet at the start pose", value_of(*b, {"support_margin_in"}), "in", ""});
    out.push_back({"total |joint torque| standing, inverse statics at the start pose", value_of(*b, {"standing_torque_total_abs_Nm"}), "N*m",
                   "rises as gamma turns outward (fig. 109)"});
    record::Metric sim_torque{"total |joint torque| standing, simulation mean after settle",
                              value_of(m, {"joint_torque", "simulation_mean_total_abs_Nm"}), "N*m", ""};
    if (std::isnan(sim_torque.value)) sim_torque.why = "no logged sample after walking.settle";
    out.push_back(sim_torque);
    // Seed 10.4: the actuators' strength, standing.
    if (const json* c = at_path(*b, {"actuator_capacity"})) {
      out.push_back({"joints short of torque standing, at the start pose", value_of(*c, {"short_at_pose"}), "", ""});
      out.push_back({"joints short of torque standing, at the weakest angle of their ROM", value_of(*c, {"short_at_weakest_angle"}), "", ""});
      // The name stays the same whichever joint is worst, so studies can summarise it; the joint
      // is balance.actuator_capacity.worst_joint.
      out.push_back({"standing torque / capacity, worst joint", 100 * value_of(*c, {"worst_use"}), "%", ""});
      // Per joint, for the studies that change one joint (front_beta_moment_arm).
      if (per_joint && c->contains("joints"))
        for (const auto& j : (*c)["joints"]) {
          const std::string name = j["joint"].get<std::string>();
          out.push_back({name + " standing torque / capacity", 100 * value_of(j, {"use"}), "%", ""});
          out.push_back({name + " standing torque / capacity at the weakest angle", 100 * value_of(j, {"use_at_weakest"}), "%", ""});
        }
    }
  }
  // The real robot's loop and link (backend hardware): timing, drops, what the safety layer did.
  if (const json* h = at_path(m, {"hardware"})) {
    out.push_back({"control loop period p50", value_of(*h, {"loop", "period_us", "p50"}), "us", ""});
    out.push_back({"control loop period p99", value_of(*h, {"loop", "period_us", "p99"}), "us", ""});
    out.push_back({"control loop period max", value_of(*h, {"loop", "period_us", "max"}), "us", ""});
    out.push_back({"control loop jitter (wake-up after deadline) p50", value_of(*h, {"loop", "jitter_us", "p50"}), "us", ""});
    out.push_back({"control loop jitter p99", value_of(*h, {"loop", "jitter_us", "p99"}), "us", ""});
    out.push_back({"control loop jitter max", value_of(*h, {"loop", "jitter_us", "max"}), "us", ""});
    out.push_back({"control loop overruns", value_of(*h, {"loop", "overruns"}), "", ""});
    out.push_back({"link frames dropped (CRC, MAC, replayed, stale, other peer, malformed)", value_of(*h, {"link", "dropped"}), "", ""});
    out.push_back({"safety: duty changes cut to the rate limit", value_of(*h, {"safety", "rate_limited"}), "", ""});
    out.push_back({"safety: inlets held closed at a soft limit", value_of(*h, {"safety", "soft_limited"}), "", ""});
    out.push_back({"safety: inlets held closed above the line pressure limit", value_of(*h, {"safety", "pressure_limited"}), "", ""});
  }
  // Seed 10.4 in ground walking: the measured poses' static torque against the pairs' capacity.
  if (const json* c = at_path(m, {"walking_capacity"}); c && c->contains("short")) {
    out.push_back({"joints short of torque in ground walking", value_of(*c, {"short"}), "", ""});
    out.push_back({"walking torque / capacity, worst joint", 100 * value_of(*c, {"worst_use"}), "%", ""});
  }
  if (per_joint && m.contains("joints"))
    for (const auto& [name, j] : m["joints"].items()) {
      for (const auto& [label, leaf] : {std::pair{" mean |error|", "mean_abs_deg"}, std::pair{" max |error|", "max_abs_deg"}}) {
        record::Metric r{name + label, value_of(j, {leaf}), "deg", ""};
        if (std::isnan(r.value)) r.why = text_of(at_path(j, {"reason"}));
        out.push_back(r);
      }
    }
  if (m.contains("feet"))
    for (const auto& [name, f] : m["feet"].items()) {
      record::Metric r{name + " mean foot position error", value_of(f, {"mean_norm_in"}), "in", ""};
      if (std::isnan(r.value)) r.why = text_of(at_path(f, {"reason"}));
      out.push_back(r);
    }
  // Seed 9.6: the CF joint drags in forward swing; the lowest of all legs per point and phase.
  if (const json* c = at_path(m, {"clearance", "all_legs"}))
    for (const auto& [point, label] : {std::pair{"coxa_I_end", "coxa I end"}, std::pair{"cf", "CF joint"}, std::pair{"ft", "FT joint"}})
      for (const auto& [phase, leaf] : {std::pair{"swing", "swing_min_in"}, std::pair{"stance", "stance_min_in"}})
        out.push_back({fmt::format("min {} clearance in {}", label, phase), value_of(*c, {point, leaf}), "in", ""});
  if (const json* legs = at_path(m, {"clearance", "legs"}))
    for (const auto& [leg, e] : legs->items()) out.push_back({leg + " min CF joint clearance in swing", value_of(e, {"cf", "swing_min_in"}), "in", ""});
  if (const json* legs = at_path(m, {"swing_use", "legs"}))
    for (const auto& [leg, e] : legs->items()) {
      out.push_back({leg + " foot forward reach", value_of(e, {"foot_forward_reach_in"}), "in", ""});
      if (e.contains("beta_range_per_swing_deg")) {
        record::Metric r{leg + " beta range per swing", value_of(e, {"beta_range_per_swing_deg"}), "deg", ""};
        if (std::isnan(r.value)) r.why = text_of(at_path(e, {"beta_reason"}));
        out.push_back(r);
      }
    }
  if (m.contains("contacts") && m["contacts"].contains("counts"))
    for (const auto& [part, n] : m["contacts"]["counts"].items()) out.push_back({"ground contacts of " + part, n.get<double>(), "", ""});
  // Standard litres: L at standard conditions (ANR, 20 degC and 100 kPa), said in the name.
  out.push_back(row(m, "air used at standard conditions", "air", "used_std_litres", "L"));
  out.push_back(row(m, "air per second at standard conditions", "air", "std_litres_per_s", "L/s"));
  if (at_path(m, {"air", "std_litres_per_m"})) out.push_back(row(m, "air per metre walked at standard conditions", "air", "std_litres_per_m", "L/m"));
  if (const json* sc = at_path(m, {"stance_control"})) {
    out.push_back({"stance control: joint-ticks short of torque", value_of(*sc, {"torque_shortfall_joint_ticks"}), "", ""});
    out.push_back({"stance control: share of joint-ticks short of torque", 100 * value_of(*sc, {"torque_shortfall_fraction"}), "%", ""});
    out.push_back({"stance control: touch-downs", value_of(*sc, {"touchdowns"}), "", ""});
    out.push_back({"stance control: largest pressure demand step per period", value_of(*sc, {"largest_demand_step_kpa"}), "kPa", "20 (the issue's bound)"});
  }
  out.push_back(row(m, "real-time factor", "real_time", "factor", ""));
  return out;
}

record::Table walking_joint_error_table(const json& m) {
  record::Table t;
  t.title = "Joint tracking error [deg]: mean / max of actual - desired, in absolute value";
  t.note = "Over the metrics window (after settle, whole cycles where the gait has a period); the same numbers are in "
           "metrics.json as '<LEG>.<joint> mean |error|' and 'max |error|'.";
  if (!m.contains("joints") || !m["joints"].is_object()) return t;
  std::vector<std::string> legs, joints;
  for (const auto& [key, j] : m["joints"].items()) {
    if (!is_leg_joint_key(key)) continue;
    const auto dot = key.find('.');
    const std::string leg = key.substr(0, dot), joint = key.substr(dot + 1);
    if (std::find(legs.begin(), legs.end(), leg) == legs.end()) legs.push_back(leg);
    if (std::find(joints.begin(), joints.end(), joint) == joints.end()) joints.push_back(joint);
  }
  // The tree's keys are sorted by name; show the robot's order (front to rear, right then left;
  // proximal to distal joints), anything else after it.
  auto order = [](std::vector<std::string>& v, std::vector<std::string> canonical) {
    std::stable_sort(v.begin(), v.end(), [&](const std::string& a, const std::string& b) {
      auto rank = [&](const std::string& x) { return std::find(canonical.begin(), canonical.end(), x) - canonical.begin(); };
      return rank(a) < rank(b);
    });
  };
  order(legs, {"RF", "RM", "RR", "LF", "LM", "LR"});
  order(joints, {"gamma", "beta", "alpha", "cf", "ft"});
  t.header.push_back("joint");
  t.header.insert(t.header.end(), legs.begin(), legs.end());
  const json& all = m["joints"];
  for (const auto& joint : joints) {
    std::vector<std::string> r{joint};
    for (const auto& leg : legs) {
      const std::string key = leg + "." + joint;
      if (!all.contains(key)) {
        r.push_back("-");  // the rear legs have no gamma joint
        continue;
      }
      const double mean = value_of(all[key], {"mean_abs_deg"}), max = value_of(all[key], {"max_abs_deg"});
      r.push_back(std::isnan(mean) ? "n/a" : fmt::format("{:.2f} / {:.2f}", mean, max));
    }
    t.rows.push_back(std::move(r));
  }
  return t;
}

}  // namespace blaberus::analysis
