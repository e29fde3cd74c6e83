#pragma once
// Joint rates from angle readings alone, as Robot V has to get them: its interface measures joint
// angles (potentiometers, 8-bit A/D) and line pressures, no velocities (seed sections 1, 8.1).
//
// The estimator is a filtered backward difference: per joint, with dt the time since the last
// angle reading,
//   d_k = (q_k - q_{k-1}) / dt,   v_k = v_{k-1} + a (d_k - v_{k-1}),   a = 1 - exp(-2 pi fc dt)
// a first-order low pass of cutoff fc on the difference (exact for any dt, so a dropout that
// stretches dt needs no special case). The low pass is what makes 8-bit readings usable: one
// count in one 1 ms tick is a difference of several rad/s, which the filter spreads over its time
// constant 1/(2 pi fc). Its price is a lag of about 1/(2 pi fc) + dt/2 (6.9 ms at 25 Hz and
// 1 kHz) on a slow signal. The first reading of a joint (and the first after reset) gives 0.
#include <vector>

namespace blaberus::control {

class VelocityEstimator {
 public:
  VelocityEstimator() = default;
  // cutoff_hz > 0 (InputError otherwise); cutoff_hz = infinity gives the plain backward difference.
  VelocityEstimator(int joints, double cutoff_hz);

  // Feeds joint j's angle reading `q` [rad] taken at time `t` [s]; returns the new estimate
  // [rad/s]. A reading at or before the previous one's time leaves the estimate as it was.
  double update(int j, double q, double t);
  double estimate(int j) const { return v_.at(static_cast<std::size_t>(j)); }
  void reset();  // every joint as before its first reading

 private:
  double fc_ = 0;
  std::vector<double> prev_q_, prev_t_, v_;
  double gain_dt_ = -1, gain_ = 1;  // the filter gain for the last interval (every joint and tick share it)
  std::vector<char> primed_;
};

}  // namespace blaberus::control
