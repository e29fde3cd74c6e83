#pragma once
// The pre-planned tripod (seed section 4.1): RF, RR and LM against RM, LF and LR, half a cycle
// apart; every leg covers its own stroke in the same stance time, so all legs share one period
// (the seed's rear legs move at half the front legs' speed).
#include "gait/generator.h"

namespace blaberus::gait {

class TripodGait : public Gait {
 public:
  TripodGait(std::vector<FootPath> paths, double period, double stance_fraction);
  // Phase of a leg at time t in cycles [0, 1): 0 = stance starts at the AEP.
  double phase(int leg, double t) const;
  static double offset(int leg) { return (leg == 0 || leg == 2 || leg == 4) ? 0.0 : 0.5; }

 protected:
  void do_step(double t, double dt, std::span<const double> measured_x) override;

 private:
  double period_, stance_fraction_;
};

}  // namespace blaberus::gait
