#pragma once
// A plant without dynamics: every joint follows its position target ideally, or through a
// first-order lag (time constant `lag`) after a dead time (`delay`). It accepts only position
// targets and reports joint angles (and their rate); gait scenarios run on it far faster than
// real time.
#include <deque>
#include <vector>

#include "model/model.h"
#include "sim/plant.h"

namespace blaberus::sim {

struct KinematicPlantOptions {
  double lag = 0.0;     // [s]; 0: the target is reached at once
  Ticks delay = 0;      // base ticks before a written target takes effect
  std::vector<double> initial;  // joint angles at reset [rad]; empty: all zero
};

class KinematicPlant : public Plant {
 public:
  KinematicPlant(PlantLayout layout, Clock clock, KinematicPlantOptions options = {});
  InterfaceSet accepts(int) const override { return CommandInterface::Position; }
  double angle(int joint) const { return angle_.at(static_cast<std::size_t>(joint)); }

 protected:
  void do_read(Sensors& out) override;
  void do_write(const Commands& cmd) override;
  Ticks do_advance(Ticks n) override;
  void do_safe_state(SafeStateMode) override {}  // no air: holding still is the only safe state
  void do_reset() override;

 private:
  void follow(Ticks n);  // moves angles towards target_ over n ticks
  KinematicPlantOptions o_;
  std::vector<double> angle_, rate_, target_;
  bool has_target_ = false;
  struct Pending {
    Ticks at;
    std::vector<double> target;
  };
  std::deque<Pending> pending_;
};

// The plant layout of a compiled model: its legs and joints in canonical order ("RF.alpha").
PlantLayout layout_of(const model::Model& model);

}  // namespace blaberus::sim
