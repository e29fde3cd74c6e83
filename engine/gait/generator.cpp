#include "gait/generator.h"

namespace blaberus::gait {

void Gait::step(double t, double dt, std::span<const double> measured_x) {
  if (previous_.empty())  // the initial state, so a transition on the first tick is logged too
    for (const auto& l : legs_) previous_.push_back(l.stance);
  do_step(t, dt, measured_x);
  for (int i = 0; i < leg_count(); ++i) {
    const bool now = legs_[static_cast<std::size_t>(i)].stance;
    if (now != previous_[static_cast<std::size_t>(i)])
      events_.push_back(GaitEvent{t, i, !now, legs_[static_cast<std::size_t>(i)].target.x()});
    previous_[static_cast<std::size_t>(i)] = now;
  }
}

}  // namespace blaberus::gait
