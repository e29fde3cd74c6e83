#pragma once
// The Cruse network as the seed's chapter 4 and appendix cruseControl() describe it: each leg
// walks from the AEP back until its foot passes its PEP target, then swings at constant speed to
// the AEP; the PEP target is the nominal PEP shifted by the summed influences of its neighbours
// (figure 36): mechanism 1 (backward step, inhibits swing), mechanism 2 (forward pulse, excites
// swing) and mechanism 5 (forward ramp during the sender's stance), scaled by table 7.
#include <cstdint>
#include <vector>

#include "dsl/gait_config.h"
#include "gait/generator.h"
#include "gait/path_check.h"

namespace blaberus::gait {

struct CruseOptions {
  dsl::CruseTiming timing = dsl::CruseTiming::Text;
  std::int64_t window_ticks = 60;       // the text timing's 60 ms, in control ticks
  double appendix_fraction = 0.1;
  dsl::MechanismSet ipsi{1.0325, 2.0, 7.25}, contra{0.3, 0.1, 3.08};
  double m1 = -2 * 0.0254, m2 = 2 * 0.0254, m5 = 0.5 * 0.0254;  // magnitudes [m]
  dsl::StrokePolicy policy = dsl::StrokePolicy::EqualStanceDuration;
  double speed = 12 * 0.0254, swing_speed = 16 * 0.0254;  // front legs [m/s]
  double speed_ramp = 2.0;                               // [1/s]
  std::vector<double> initial_phases;                    // per leg, cycles
  std::vector<PepRange> pep_ranges;                      // per leg; empty: [PEP, AEP - 1 in]
};

CruseOptions cruse_options(const dsl::GaitConfig& cfg, double control_dt);

struct CruseSignals {
  bool m1 = false, m2 = false;
  double m5 = 0;  // 0.5 * (AEP - x) / (AEP - PEP) during stance, as the appendix code
};

class CruseGait : public Gait {
 public:
  CruseGait(std::vector<FootPath> paths, CruseOptions opts);

  void command_speed(double v) { commanded_ = v; }
  double commanded_speed() const { return commanded_; }
  double stance_speed() const { return speed_; }  // the ramped speed of the reference (front) leg

  double pep_target(int leg) const { return legs_state_[static_cast<std::size_t>(leg)].target; }
  const CruseSignals& signals(int leg) const { return legs_state_[static_cast<std::size_t>(leg)].out; }
  std::int64_t clamp_count(int leg) const { return legs_state_[static_cast<std::size_t>(leg)].clamps; }
  std::int64_t held_ticks(int leg) const { return legs_state_[static_cast<std::size_t>(leg)].held; }
  double leg_speed_scale(int leg) const;  // stance and swing speed of the leg / the front leg's

 protected:
  void do_step(double t, double dt, std::span<const double> measured_x) override;

 private:
  struct LegState {
    bool stance = true;
    double x = 0, start = 0, target = 0;
    std::int64_t ticks = 0;  // control ticks since the last transition
    CruseSignals out;
    bool clamped = false;
    std::int64_t clamps = 0, held = 0;
  };
  void update_signals(int i);
  void update_target(int i);
  double shift_from(int sender, const dsl::MechanismSet& f, bool m1, bool m2, bool m5) const;

  CruseOptions o_;
  double commanded_, speed_;
  std::vector<LegState> legs_state_;
};

}  // namespace blaberus::gait
