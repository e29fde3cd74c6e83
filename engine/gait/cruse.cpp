#include "gait/cruse.h"

#include <algorithm>
#include <cmath>

namespace blaberus::gait {

CruseOptions cruse_options(const dsl::GaitConfig& cfg, double control_dt) {
  CruseOptions o;
  o.timing = cfg.cruse.timing;
  o.window_ticks = std::max<std::int64_t>(1, std::llround(cfg.cruse.window.si / control_dt));
  o.appendix_fraction = cfg.cruse.appendix_stroke_fraction;
  o.ipsi = cfg.cruse.ipsilateral;
  o.contra = cfg.cruse.contralateral;
  o.m1 = cfg.cruse.magnitudes.m1.si;
  o.m2 = cfg.cruse.magnitudes.m2.si;
  o.m5 = cfg.cruse.magnitudes.m5.si;
  o.policy = cfg.policy;
  o.speed = cfg.speed.si;
  o.swing_speed = cfg.swing_speed.si;
  o.speed_ramp = cfg.speed_ramp.si;
  o.initial_phases = cfg.cruse.initial_phases;
  return o;
}

CruseGait::CruseGait(std::vector<FootPath> paths, CruseOptions opts)
    : Gait(std::move(paths)), o_(std::move(opts)), commanded_(o_.speed), speed_(o_.speed), legs_state_(paths_.size()) {
  if (o_.pep_ranges.empty())
    for (const auto& p : paths_) o_.pep_ranges.push_back(PepRange{p.pep, std::max(p.pep, p.aep - 0.0254)});
  for (int i = 0; i < leg_count(); ++i) {
    const FootPath& fp = paths_[static_cast<std::size_t>(i)];
    LegState& s = legs_state_[static_cast<std::size_t>(i)];
    const double phase = i < static_cast<int>(o_.initial_phases.size()) ? o_.initial_phases[static_cast<std::size_t>(i)] : 0.0;
    // The phase within one nominal cycle (no influences): stance AEP -> PEP, then swing back.
    const double v = o_.speed * leg_speed_scale(i), u = o_.swing_speed * leg_speed_scale(i);
    const double t_stance = fp.stroke() / v, t_swing = fp.stroke() / u;
    const double beta = t_stance / (t_stance + t_swing);
    s.stance = phase < beta;
    s.target = fp.pep;
    if (s.stance) {
      s.x = fp.aep - fp.stroke() * phase / beta;
    } else {
      s.x = fp.pep + fp.stroke() * (phase - beta) / (1 - beta);
      s.start = fp.pep;
    }
    s.ticks = 1000000;  // long past any transition: no pulses at the start
    update_signals(i);
    legs_[static_cast<std::size_t>(i)].stance = s.stance;
    legs_[static_cast<std::size_t>(i)].target = s.stance ? fp.stance_point(s.x) : fp.swing_point(s.x, s.start);
  }
  for (int i = 0; i < leg_count(); ++i) update_target(i);
}

double CruseGait::leg_speed_scale(int leg) const {
  if (o_.policy == dsl::StrokePolicy::EqualGroundSpeed) return 1.0;
  return paths_[static_cast<std::size_t>(leg)].stroke() / paths_[0].stroke();
}

void CruseGait::update_signals(int i) {
  LegState& s = legs_state_[static_cast<std::size_t>(i)];
  const FootPath& fp = paths_[static_cast<std::size_t>(i)];
  CruseSignals& out = s.out;
  if (o_.timing == dsl::CruseTiming::Text) {
    out.m1 = !s.stance || s.ticks < o_.window_ticks;
    out.m2 = s.stance && s.ticks >= o_.window_ticks && s.ticks < 2 * o_.window_ticks;
  } else {
    out.m1 = !s.stance;
    out.m2 = s.stance && s.x > fp.aep - fp.stroke() * o_.appendix_fraction;
  }
  out.m5 = s.stance ? 0.5 * std::max(0.0, (fp.aep - s.x) / fp.stroke()) : 0.0;
}

double CruseGait::shift_from(int sender, const dsl::MechanismSet& f, bool m1, bool m2, bool m5) const {
  const CruseSignals& s = legs_state_[static_cast<std::size_t>(sender)].out;
  double shift = 0;
  if (m1 && s.m1) shift += f.m1 * o_.m1;
  if (m2 && s.m2) shift += f.m2 * o_.m2;
  if (m5) shift += f.m5 * o_.m5 * s.m5;
  return shift;
}

// Figure 36 and the appendix's target equations: front legs hear the ipsilateral middle leg
// (1, 2) and their mate (2, 5); middle legs the ipsilateral front (5), rear (1, 2) and their
// mate (2, 5); rear legs the ipsilateral middle (5) and their mate (1, 2, 5).
void CruseGait::update_target(int i) {
  const int side = i / 3, type = i % 3;
  double shift = 0;
  if (type == 0) {
    shift += shift_from(leg_at(side, 1), o_.ipsi, true, true, false);
    shift += shift_from(contralateral(i), o_.contra, false, true, true);
  } else if (type == 1) {
    shift += shift_from(leg_at(side, 0), o_.ipsi, false, false, true);
    shift += shift_from(leg_at(side, 2), o_.ipsi, true, true, false);
    shift += shift_from(contralateral(i), o_.contra, false, true, true);
  } else {
    shift += shift_from(leg_at(side, 1), o_.ipsi, false, false, true);
    shift += shift_from(contralateral(i), o_.contra, true, true, true);
  }
  shift *= leg_speed_scale(i);  // equal stance duration: shifts in proportion to the stroke
  LegState& s = legs_state_[static_cast<std::size_t>(i)];
  const PepRange& r = o_.pep_ranges[static_cast<std::size_t>(i)];
  const double raw = paths_[static_cast<std::size_t>(i)].pep + shift;
  s.target = std::clamp(raw, r.lo, r.hi);
  const bool clamped = s.target != raw;
  if (clamped && !s.clamped) ++s.clamps;
  s.clamped = clamped;
}

void CruseGait::do_step(double, double dt, std::span<const double> measured_x) {
  // The appendix's stance-speed ramp: geometric towards the command until within 2.5 %.
  const double k = 1.0 + o_.speed_ramp * dt;
  if (speed_ < commanded_ * 0.975) speed_ = std::min(speed_ * k, commanded_);
  else if (speed_ > commanded_ * 1.025) speed_ = std::max(speed_ / k, commanded_);
  else speed_ = commanded_;
  for (int i = 0; i < leg_count(); ++i) {
    LegState& s = legs_state_[static_cast<std::size_t>(i)];
    const FootPath& fp = paths_[static_cast<std::size_t>(i)];
    const double scale = leg_speed_scale(i);
    const double lo = o_.pep_ranges[static_cast<std::size_t>(i)].lo;
    ++s.ticks;
    if (s.stance) {
      s.x -= speed_ * scale * dt;
      if (s.x < lo) {  // the workspace edge: wait there for the real foot
        s.x = lo;
        ++s.held;
      }
      // Swing starts when the virtual foot and the measured one (FK of the sensed angles, the
      // seed's section 10.5 fix) have both passed the target.
      const double measured = i < static_cast<int>(measured_x.size()) ? measured_x[static_cast<std::size_t>(i)] : s.x;
      if (s.x < s.target && measured < s.target) {
        s.stance = false;
        s.start = s.x;
        s.ticks = 0;
      }
    } else {
      s.x += o_.swing_speed * scale * dt;
      if (s.x >= fp.aep) {
        s.x = fp.aep;
        s.stance = true;
        s.ticks = 0;
      }
    }
    update_signals(i);
    legs_[static_cast<std::size_t>(i)].stance = s.stance;
    legs_[static_cast<std::size_t>(i)].target = s.stance ? fp.stance_point(s.x) : fp.swing_point(s.x, s.start);
  }
  for (int i = 0; i < leg_count(); ++i) update_target(i);
}

}  // namespace blaberus::gait
