#pragma once
// A plant without dynamics: every joint follows its position target ideally, or through a
// first-order lag (time constant `lag`) after a dead time (`delay`). It accepts only position
// targets and reports joint angles (and their rate); gait scenarios run on it far faster than
// real time.
#include <deque>
#include <vector>

#include "seam/plant.h"

namespace blaberus::sim {

struct KinematicPlantOptions {
  double lag = 0.0;     // [s]; 0: the target is reached at once
  seam::Ticks delay = 0;  // base ticks before a written target takes effect
  std::vector<double> initial;  // joint angles at reset [rad]; empty: all zero
};

class KinematicPlant : public seam::Plant {
 public:
  // What it accepts (position targets) and measures (angles and their rate), without a plant.
  static seam::PlantInterfaces declaration(seam::PlantLayout layout);

  KinematicPlant(seam::PlantLayout layout, seam::Clock clock, KinematicPlantOptions options = {});
  double angle(int joint) const { return angle_.at(static_cast<std::size_t>(joint)); }

 protected:
  void do_read(seam::Sensors& out) override;
  void do_write(const seam::Commands& cmd) override;
  seam::Ticks do_advance(seam::Ticks n) override;
  void do_safe_state(seam::SafeStateMode) override {}  // no air: holding still is the only safe state
  void do_reset() override;

 private:
  void follow(seam::Ticks n);  // moves angles towards target_ over n ticks
  KinematicPlantOptions o_;
  std::vector<double> angle_, rate_, target_;
  bool has_target_ = false;
  struct Pending {
    seam::Ticks at;
    std::vector<double> target;
  };
  std::deque<Pending> pending_;
};

}  // namespace blaberus::sim
