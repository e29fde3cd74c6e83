// Chapter 6 metrics of a walking trace. Every section checks its own inputs and says why it is
// null instead of throwing: a dynamics run that fell or stopped early still gets a report.
#include "analysis/walking_metrics.h"

#include "analysis/clearance.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>

namespace blaberus::analysis {
namespace {

using json = nlohmann::json;
constexpr double kIn = 0.0254;
constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json with_reason(json e, const std::string& why) {
  e["reason"] = why;
  return e;
}

// Running min / max / mean of the finite values fed in.
struct Stats {
  double lo = INFINITY, hi = -INFINITY, sum = 0, abs_sum = 0, abs_max = 0;
  int n = 0, nan = 0;
  void add(double v) {
    if (!std::isfinite(v)) {
      ++nan;
      return;
    }
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    sum += v;
    abs_sum += std::abs(v);
    abs_max = std::max(abs_max, std::abs(v));
    ++n;
  }
  double range() const { return n ? hi - lo : kNaN; }
  double mean() const { return n ? sum / n : kNaN; }
  double mean_abs() const { return n ? abs_sum / n : kNaN; }
  double max_abs() const { return n ? abs_max : kNaN; }
};

// The samples the metrics use: [first, last] by index, [t0, t1] in time.
struct Window {
  std::string reason;  // why there is no window at all (then nothing time-based is computed)
  std::size_t first = 0, last = 0;
  double t0 = 0, t1 = 0;
  int cycles = -1;          // whole cycles in [t0, t1]; -1: cycle_period 0, the whole window
  std::string cycle_note;   // why fewer than one cycle fits
  bool has_cycles() const { return cycles >= 1; }
};

Window make_window(const WalkingTrace& tr) {
  Window w;
  const auto& t = tr.t;
  auto fail = [&w](std::string why) {
    w.reason = std::move(why);
    return w;
  };
  if (t.empty()) return fail("the trace has no samples");
  for (std::size_t i = 0; i < t.size(); ++i)
    if (!std::isfinite(t[i]) || (i > 0 && t[i] < t[i - 1])) return fail(fmt::format("t is not finite and increasing at sample {}", i));
  const auto it = std::lower_bound(t.begin(), t.end(), tr.settle);
  if (it == t.end()) return fail(fmt::format("no samples after the settle time {:g} s (the trace ends at {:g} s)", tr.settle, t.back()));
  w.first = static_cast<std::size_t>(it - t.begin());
  w.t0 = t[w.first];
  w.t1 = t.back();
  w.last = t.size() - 1;
  if (!(tr.cycle_period > 0) || !std::isfinite(tr.cycle_period)) return w;
  const double span = w.t1 - w.t0;
  w.cycles = static_cast<int>(std::floor(span / tr.cycle_period + 1e-9));
  if (w.cycles < 1) {
    w.cycle_note = fmt::format("fewer than one gait cycle after settle: {:g} s of samples, cycle {:g} s", span, tr.cycle_period);
    return w;  // errors still use every sample after settle
  }
  w.t1 = std::min(t.back(), w.t0 + w.cycles * tr.cycle_period);
  while (w.last > w.first && t[w.last] > w.t1 + 1e-9 * std::max(1.0, std::abs(w.t1))) --w.last;
  return w;
}

// Linear interpolation of a sampled signal at time tau inside [t.front(), t.back()].
template <class V>
V at_time(const std::vector<double>& t, const std::vector<V>& v, double tau) {
  auto hi = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), tau) - t.begin());
  if (hi >= t.size()) hi = t.size() - 1;
  if (hi == 0 || t[hi] == tau) return v[hi];
  const double s = (tau - t[hi - 1]) / (t[hi] - t[hi - 1]);
  return v[hi - 1] + s * (v[hi] - v[hi - 1]);
}

// One component of the body state over [a, b]: the samples inside and the interpolated ends.
template <class Fn>
Stats span_stats(const WalkingTrace& tr, const std::vector<Eigen::Vector3d>& v, double a, double b, Fn&& fn) {
  Stats s;
  s.add(fn(at_time(tr.t, v, a)));
  s.add(fn(at_time(tr.t, v, b)));
  const double eps = 1e-9 * std::max(1.0, std::abs(b));
  for (auto i = static_cast<std::size_t>(std::lower_bound(tr.t.begin(), tr.t.end(), a) - tr.t.begin()); i < tr.t.size() && tr.t[i] <= b + eps; ++i)
    s.add(fn(v[i]));
  return s;
}

std::string leg_name(const WalkingTrace& tr, int leg) {
  if (leg < 0) return "body";
  return static_cast<std::size_t>(leg) < tr.leg_names.size() ? tr.leg_names[static_cast<std::size_t>(leg)] : fmt::format("leg {}", leg);
}

std::string length_reason(const char* what, std::size_t have, std::size_t want) {
  return fmt::format("{} has {} samples, t has {}", what, have, want);
}

json joint_errors(const WalkingTrace& tr, const Window& w) {
  json out = json::object();
  const std::size_t joints = std::max(tr.q.size(), tr.q_des.size());
  for (std::size_t j = 0; j < joints; ++j) {
    const std::string name = j < tr.joint_names.size() ? tr.joint_names[j] : fmt::format("joint {}", j);
    json e = {{"leg", j < tr.joint_leg.size() ? json(leg_name(tr, tr.joint_leg[j])) : json(nullptr)}};
    Stats s;
    if (!w.reason.empty()) e["reason"] = w.reason;
    else if (j >= tr.q.size() || j >= tr.q_des.size()) e["reason"] = "desired or actual angles missing";
    else if (tr.q[j].size() != tr.t.size() || tr.q_des[j].size() != tr.t.size())
      e["reason"] = length_reason("q or q_des", std::min(tr.q[j].size(), tr.q_des[j].size()), tr.t.size());
    else
      for (std::size_t i = w.first; i <= w.last; ++i) s.add((tr.q[j][i] - tr.q_des[j][i]) * kDeg);
    if (s.n == 0 && !e.contains("reason")) e["reason"] = "no finite samples in the window";
    e["mean_abs_deg"] = num(s.mean_abs());
    e["max_abs_deg"] = num(s.max_abs());
    e["mean_deg"] = num(s.mean());
    e["samples"] = s.n;
    e["nan_samples"] = s.nan;
    out[name] = std::move(e);
  }
  return out;
}

json foot_errors(const WalkingTrace& tr, const Window& w) {
  json out = json::object();
  for (std::size_t l = 0; l < std::max(tr.foot.size(), tr.foot_des.size()); ++l) {
    json e = json::object();
    Stats norm, ax[3];
    if (!w.reason.empty()) e["reason"] = w.reason;
    else if (l >= tr.foot.size() || l >= tr.foot_des.size()) e["reason"] = "desired or actual foot positions missing";
    else if (tr.foot[l].size() != tr.t.size() || tr.foot_des[l].size() != tr.t.size())
      e["reason"] = length_reason("foot or foot_des", std::min(tr.foot[l].size(), tr.foot_des[l].size()), tr.t.size());
    else
      for (std::size_t i = w.first; i <= w.last; ++i) {
        const Eigen::Vector3d d = tr.foot[l][i] - tr.foot_des[l][i];
        if (!d.allFinite()) {
          ++norm.nan;
          continue;
        }
        norm.add(d.norm());
        for (int a = 0; a < 3; ++a) ax[a].add(d(a));
      }
    if (norm.n == 0 && !e.contains("reason")) e["reason"] = "no finite samples in the window";
    e["mean_norm_in"] = num(norm.mean() / kIn);
    e["mean_norm_m"] = num(norm.mean());
    e["max_norm_in"] = num(norm.max_abs() / kIn);
    e["max_norm_m"] = num(norm.max_abs());
    for (int a = 0; a < 3; ++a)
      e[std::string(1, "xyz"[a])] = {{"mean_abs_in", num(ax[a].mean_abs() / kIn)}, {"mean_abs_m", num(ax[a].mean_abs())},
                                     {"min_in", num(ax[a].lo / kIn)},           {"max_in", num(ax[a].hi / kIn)},
                                     {"range_in", num(ax[a].range() / kIn)},    {"range_m", num(ax[a].range())}};
    e["samples"] = norm.n;
    e["nan_samples"] = norm.nan;
    out[leg_name(tr, static_cast<int>(l))] = std::move(e);
  }
  return out;
}

// Why the whole-cycle body metrics cannot be computed, or "" when they can.
std::string body_window_reason(const WalkingTrace& tr, const Window& w, const std::vector<Eigen::Vector3d>& v, const char* what) {
  if (!w.reason.empty()) return w.reason;
  if (v.size() != tr.t.size()) return length_reason(what, v.size(), tr.t.size());
  if (!w.cycle_note.empty()) return w.cycle_note;
  if (!(w.t1 > w.t0)) return "the window after settle has no duration";
  return "";
}

// Per-cycle spans [t0 + k P, t0 + (k + 1) P]; the whole window when there is no cycle period.
std::vector<std::pair<double, double>> cycle_spans(const WalkingTrace& tr, const Window& w) {
  if (!w.has_cycles()) return {{w.t0, w.t1}};
  std::vector<std::pair<double, double>> s;
  for (int k = 0; k < w.cycles; ++k) s.emplace_back(w.t0 + k * tr.cycle_period, std::min(w.t1, w.t0 + (k + 1) * tr.cycle_period));
  return s;
}

// Mean backward speed [m/s] of the feet in commanded stance and on the ground (every foot when no
// contact was recorded), in the body frame, by central differences; NaN without samples.
double stance_feet_speed(const WalkingTrace& tr, const Window& w) {
  Stats s;
  for (std::size_t l = 0; l < tr.foot.size() && l < tr.stance.size(); ++l) {
    const auto& f = tr.foot[l];
    const bool contact = l < tr.foot_contact.size() && tr.foot_contact[l].size() == tr.t.size();
    if (f.size() != tr.t.size() || tr.stance[l].size() != tr.t.size()) continue;
    for (std::size_t k = std::max<std::size_t>(w.first, 1); k + 1 <= w.last && k + 1 < f.size(); ++k) {
      if (!tr.stance[l][k] || (contact && !tr.foot_contact[l][k])) continue;
      const double dt = tr.t[k + 1] - tr.t[k - 1];
      if (dt > 0) s.add(-(f[k + 1].x() - f[k - 1].x()) / dt);
    }
  }
  return s.mean();
}

json forward_velocity(const WalkingTrace& tr, const Window& w) {
  json e = {{"in_per_s", nullptr}, {"m_per_s", nullptr}, {"cycles", w.has_cycles() ? json(w.cycles) : json(nullptr)}};
  if (auto r = body_window_reason(tr, w, tr.body_pos, "body_pos"); !r.empty()) return with_reason(e, r);
  const double x0 = at_time(tr.t, tr.body_pos, w.t0).x(), x1 = at_time(tr.t, tr.body_pos, w.t1).x();
  e["window_s"] = w.t1 - w.t0;
  if (!std::isfinite(x0) || !std::isfinite(x1)) return with_reason(e, "the body position is NaN at an end of the window");
  const double v = (x1 - x0) / (w.t1 - w.t0);
  e["in_per_s"] = num(v / kIn);
  e["m_per_s"] = num(v);
  // Slip (seed 10.6): the body's speed over the speed the gait moves its stance feet at.
  if (tr.stance_speed.size() == tr.t.size()) {
    Stats stroke;
    for (std::size_t k = w.first; k <= w.last && k < tr.stance_speed.size(); ++k) stroke.add(tr.stance_speed[k]);
    if (stroke.n > 0 && stroke.mean() > 0) {
      e["stroke_speed_in_per_s"] = num(stroke.mean() / kIn);
      e["ground_over_stroke"] = num(v / stroke.mean());
      // Where the stroke goes: ground / stroke = (legs' stroke / planned) x (ground / legs'
      // stroke). The legs' stroke is how fast the feet on the ground really move back in the
      // body frame (measured angles' forward kinematics); what of it the body does not get is slip.
      const double feet = stance_feet_speed(tr, w);
      if (std::isfinite(feet) && feet > 0) {
        e["stance_feet_speed_in_per_s"] = num(feet / kIn);
        e["feet_over_stroke"] = num(feet / stroke.mean());
        e["ground_over_feet"] = num(v / feet);
      }
    }
  }
  return e;
}

// Robot V's 18 in overall standing height (chapter 1) and its centre of mass 12.5 in above the
// stance feet (section 3.5.1).
constexpr double kSeedStandingHeight = 18 * kIn, kSeedComHeight = 12.5 * kIn;

json body_motion(const WalkingTrace& tr, const Window& w) {
  json e = {{"peak_to_peak_in", nullptr}, {"peak_to_peak_m", nullptr}, {"fraction_of_body_height", nullptr},
            {"fraction_of_standing_height", nullptr}, {"cycles", w.has_cycles() ? json(w.cycles) : json(nullptr)}};
  const auto spans = cycle_spans(tr, w);
  if (auto r = body_window_reason(tr, w, tr.body_pos, "body_pos"); !r.empty()) e["reason"] = r;
  else {
    Stats ptp;
    json per_cycle = json::array();
    for (const auto& [a, b] : spans) {
      const Stats z = span_stats(tr, tr.body_pos, a, b, [](const Eigen::Vector3d& p) { return p.z(); });
      per_cycle.push_back(num(z.range() / kIn));
      ptp.add(z.range());
    }
    e["per_cycle_in"] = per_cycle;
    if (ptp.n == 0) e["reason"] = "the body height is NaN throughout the window";
    e["peak_to_peak_in"] = num(ptp.mean() / kIn);
    e["peak_to_peak_m"] = num(ptp.mean());
    if (tr.body_height > 0) e["fraction_of_body_height"] = num(ptp.mean() / tr.body_height);
    else e["fraction_of_body_height_reason"] = "body_height is not set";
    if (tr.standing_height > 0) e["fraction_of_standing_height"] = num(ptp.mean() / tr.standing_height);
    else e["fraction_of_standing_height_reason"] = "standing_height is not set";
    // The seed's "12 % of body height" names no height: its candidates, as the seed gives them.
    e["fraction_of_seed_standing_height"] = num(ptp.mean() / kSeedStandingHeight);
    e["fraction_of_seed_com_height"] = num(ptp.mean() / kSeedComHeight);
  }
  const char* names[3] = {"roll", "pitch", "yaw"};
  const std::string rr = body_window_reason(tr, w, tr.body_rpy, "body_rpy");
  for (int a = 0; a < 3; ++a) {
    Stats whole, per_cycle;
    if (rr.empty()) {
      auto comp = [a](const Eigen::Vector3d& r) { return r(a) * kDeg; };
      whole = span_stats(tr, tr.body_rpy, w.t0, w.t1, comp);
      for (const auto& [s0, s1] : spans) per_cycle.add(span_stats(tr, tr.body_rpy, s0, s1, comp).range());
    }
    e[std::string(names[a]) + "_range_deg"] = num(whole.range());
    e[std::string(names[a]) + "_mean_cycle_range_deg"] = num(per_cycle.mean());
  }
  if (!rr.empty()) e["rotation_reason"] = rr;
  return e;
}

// Over the whole run: the lowest body, the largest tilt, and the first sample that counts as a fall.
json stability(const WalkingTrace& tr) {
  json e = {{"fell", nullptr}, {"fell_at_s", nullptr}, {"min_body_height_m", nullptr}, {"min_body_height_in", nullptr},
            {"max_abs_roll_deg", nullptr}, {"max_abs_pitch_deg", nullptr}};
  const bool pos = tr.body_pos.size() == tr.t.size() && !tr.t.empty();
  const bool rpy = tr.body_rpy.size() == tr.t.size() && !tr.t.empty();
  if (!pos) return with_reason(e, tr.t.empty() ? "the trace has no samples" : length_reason("body_pos", tr.body_pos.size(), tr.t.size()));
  Stats z, roll, pitch;
  std::string why;
  double when = kNaN;
  const double floor_z = kFallHeightFraction * tr.standing_height;
  for (std::size_t i = 0; i < tr.t.size(); ++i) {
    z.add(tr.body_pos[i].z());
    if (rpy) {
      roll.add(tr.body_rpy[i].x() * kDeg);
      pitch.add(tr.body_rpy[i].y() * kDeg);
    }
    if (!why.empty()) continue;
    if (tr.standing_height > 0 && tr.body_pos[i].z() < floor_z)
      why = fmt::format("body origin at {:.4g} m, below {:g} % of the standing height {:.4g} m", tr.body_pos[i].z(), 100 * kFallHeightFraction,
                        tr.standing_height);
    else if (rpy && std::abs(tr.body_rpy[i].x() * kDeg) > kFallTiltDeg) why = fmt::format("|roll| {:.1f} deg > {:g} deg", std::abs(tr.body_rpy[i].x() * kDeg), kFallTiltDeg);
    else if (rpy && std::abs(tr.body_rpy[i].y() * kDeg) > kFallTiltDeg) why = fmt::format("|pitch| {:.1f} deg > {:g} deg", std::abs(tr.body_rpy[i].y() * kDeg), kFallTiltDeg);
    if (!why.empty()) when = tr.t[i];
  }
  e["fell"] = !why.empty();
  e["fell_at_s"] = num(when);
  if (!why.empty()) e["fell_reason"] = why;
  e["min_body_height_m"] = num(z.lo);
  e["min_body_height_in"] = num(z.lo / kIn);
  e["max_abs_roll_deg"] = num(roll.max_abs());
  e["max_abs_pitch_deg"] = num(pitch.max_abs());
  e["nan_samples"] = z.nan;
  if (tr.standing_height <= 0) e["height_check"] = "standing_height is not set: only the tilt is checked";
  if (!rpy) e["tilt_check"] = length_reason("body_rpy", tr.body_rpy.size(), tr.t.size()) + ": only the height is checked";
  return e;
}

json contacts(const WalkingTrace& tr) {
  json counts = {{"coxa_I", 0}, {"coxa_II", 0}, {"femur", 0}, {"tibia", 0}, {"body", 0}};
  json events = json::array();
  int total = 0;
  for (const auto& c : tr.contacts) {
    if (c.start) {
      counts[c.part] = counts.value(c.part, 0) + 1;
      ++total;
    }
    events.push_back({{"t_s", num(c.t)}, {"leg", leg_name(tr, c.leg)}, {"part", c.part}, {"start", c.start}});
  }
  return {{"counts", counts}, {"total", total}, {"events", events}};
}

// Lowest height above the ground of each clearance point per leg, over the window's commanded
// swing and stance samples, and the lowest of all legs.
json clearance(const WalkingTrace& tr, const Window& w) {
  if (tr.clearance.empty()) return {{"reason", "no ground under the robot (air walking) or not computed"}};
  if (!w.reason.empty()) return {{"reason", w.reason}};
  json legs = json::object();
  std::array<Stats, 3> all_swing, all_stance;
  for (std::size_t l = 0; l < tr.leg_names.size() && l < tr.clearance.size(); ++l) {
    const auto& h = tr.clearance[l];
    if (h.size() != tr.t.size() || l >= tr.stance.size() || tr.stance[l].size() != tr.t.size()) {
      legs[tr.leg_names[l]] = {{"reason", length_reason("clearance", h.size(), tr.t.size())}};
      continue;
    }
    std::array<Stats, 3> swing, stance;
    for (std::size_t k = w.first; k <= w.last && k < h.size(); ++k)
      for (std::size_t p = 0; p < 3; ++p) {
        (tr.stance[l][k] ? stance : swing)[p].add(h[k][p]);
        (tr.stance[l][k] ? all_stance : all_swing)[p].add(h[k][p]);
      }
    json e;
    for (std::size_t p = 0; p < 3; ++p)
      e[kClearancePoints[p]] = {{"swing_min_in", num(swing[p].lo / kIn)}, {"stance_min_in", num(stance[p].lo / kIn)}};
    legs[tr.leg_names[l]] = e;
  }
  json lowest;
  for (std::size_t p = 0; p < 3; ++p)
    lowest[kClearancePoints[p]] = {{"swing_min_in", num(all_swing[p].lo / kIn)}, {"stance_min_in", num(all_stance[p].lo / kIn)}};
  return {{"legs", legs}, {"all_legs", lowest}};
}

// Seed 9.4 (figure 92): Robot V's inclined coxa puts the front foot behind its BC joint, so it
// swings forward on beta. Per leg, over the window: the farthest forward the measured foot gets
// (BC frame) and how far beta turns in each commanded swing (max - min), averaged over swings.
json swing_use(const WalkingTrace& tr, const Window& w) {
  if (!w.reason.empty()) return {{"reason", w.reason}};
  json legs = json::object();
  for (std::size_t l = 0; l < tr.leg_names.size(); ++l) {
    if (l >= tr.foot.size() || tr.foot[l].size() != tr.t.size() || l >= tr.stance.size() || tr.stance[l].size() != tr.t.size()) continue;
    json e;
    Stats x;
    for (std::size_t k = w.first; k <= w.last; ++k) x.add(tr.foot[l][k].x());
    e["foot_forward_reach_in"] = num(x.hi / kIn);
    const std::string beta = tr.leg_names[l] + ".beta";
    for (std::size_t j = 0; j < tr.joint_names.size(); ++j) {
      if (tr.joint_names[j] != beta || tr.q[j].size() != tr.t.size()) continue;
      // Whole swings only: one under way when the window opens or still going when it closes is left out.
      Stats per_swing, now;
      bool in_swing = !tr.stance[l][w.first], whole = false;
      for (std::size_t k = w.first; k <= w.last; ++k) {
        const bool swing = !tr.stance[l][k];
        if (swing && !in_swing) whole = true, now = Stats{};
        if (swing) now.add(tr.q[j][k]);
        if (in_swing && !swing && whole && now.n > 1) per_swing.add(now.hi - now.lo);
        in_swing = swing;
      }
      e["beta_range_per_swing_deg"] = per_swing.n > 0 ? num(per_swing.mean() * 180 / M_PI) : json(nullptr);
      if (per_swing.n == 0) e["beta_reason"] = "no whole swing in the window";
    }
    legs[tr.leg_names[l]] = e;
  }
  return {{"legs", legs}};
}

json ratio(const char* key, double num_v, double den, const char* why) {
  json e = {{key, den > 0 ? num(num_v / den) : json(nullptr)}};
  if (!(den > 0)) e["reason"] = why;
  return e;
}

}  // namespace

json walking_metrics(const WalkingTrace& tr) {
  const Window w = make_window(tr);
  json m;
  m["samples"] = tr.t.size();
  m["settle_s"] = num(tr.settle);
  m["cycle_period_s"] = tr.cycle_period > 0 ? num(tr.cycle_period) : json(nullptr);
  m["window"] = w.reason.empty() ? json{{"start_s", w.t0}, {"end_s", w.t1}, {"cycles", w.has_cycles() ? json(w.cycles) : json(nullptr)}}
                                 : json{{"start_s", nullptr}, {"end_s", nullptr}, {"cycles", nullptr}, {"reason", w.reason}};
  if (!w.cycle_note.empty()) m["window"]["cycles_reason"] = w.cycle_note;
  else if (w.reason.empty() && !w.has_cycles())
    m["window"]["cycles_reason"] = "no fixed cycle period (the Cruse network's steps are not periodic): every sample after settle is used";
  m["joints"] = joint_errors(tr, w);
  m["feet"] = foot_errors(tr, w);
  m["forward_velocity"] = forward_velocity(tr, w);
  m["body_motion"] = body_motion(tr, w);
  m["stability"] = stability(tr);
  m["contacts"] = contacts(tr);
  m["clearance"] = clearance(tr, w);
  m["swing_use"] = swing_use(tr, w);
  json air = ratio("std_litres_per_s", tr.air_used_std_litres, tr.sim_seconds, "sim_seconds is not set");
  air["used_std_litres"] = num(tr.air_used_std_litres);
  m["air"] = air;
  json rt = ratio("factor", tr.sim_seconds, tr.cpu_seconds, "cpu_seconds is not set");
  rt["sim_s"] = num(tr.sim_seconds);
  rt["cpu_s"] = num(tr.cpu_seconds);
  m["real_time"] = rt;
  return m;
}

}  // namespace blaberus::analysis
