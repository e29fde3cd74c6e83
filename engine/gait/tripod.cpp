#include "gait/tripod.h"

#include <cmath>

namespace blaberus::gait {

TripodGait::TripodGait(std::vector<FootPath> paths, double period, double stance_fraction)
    : Gait(std::move(paths)), period_(period), stance_fraction_(stance_fraction) {
  do_step(0.0, 0.0, {});
}

double TripodGait::phase(int leg, double t) const {
  const double p = t / period_ - offset(leg);
  return p - std::floor(p);
}

void TripodGait::do_step(double t, double, std::span<const double>) {
  for (int i = 0; i < leg_count(); ++i) {
    const FootPath& fp = paths_[static_cast<std::size_t>(i)];
    const double ph = phase(i, t);
    LegCommand& c = legs_[static_cast<std::size_t>(i)];
    c.stance = ph < stance_fraction_;
    if (c.stance) {
      c.target = fp.stance_point(fp.aep - fp.stroke() * ph / stance_fraction_);
    } else {
      const double s = (ph - stance_fraction_) / (1.0 - stance_fraction_);
      c.target = fp.swing_point(fp.pep + fp.stroke() * s, fp.pep);
    }
  }
}

}  // namespace blaberus::gait
