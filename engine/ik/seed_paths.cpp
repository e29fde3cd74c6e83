#include "ik/seed_paths.h"

#include "common/errors.h"

namespace blaberus::ik {

SeedPath seed_path(const std::string& leg_type) {
  if (leg_type == "front") return {-10.0, 0.0, 8.0, -0.25, 2.0, -8.8125};
  if (leg_type == "middle") return {-12.0, -9.0, -1.0, -0.125, -1.25, -73.0 / 8.0};
  if (leg_type == "rear") return {-10.0, -14.0, -10.0, -0.5, -12.0, -78.0};
  throw InputError("no seed validation path for leg type '" + leg_type + "'");
}

FootLoop sample_loop(const SeedPath& s, int samples, double period) {
  FootLoop loop;
  const int half = samples / 2;
  const double in = 0.0254;
  for (int i = 0; i < samples; ++i) {
    const bool swing = i < half;
    const double u = swing ? static_cast<double>(i) / half : static_cast<double>(i - half) / (samples - half);
    const double x = swing ? s.x_start_in + u * (s.x_end_in - s.x_start_in) : s.x_end_in + u * (s.x_start_in - s.x_end_in);
    const double z = swing ? s.a * x * x + s.b * x + s.c : s.stance_z_in();
    loop.t.push_back(period * static_cast<double>(i) / samples);
    loop.p.push_back(Eigen::Vector3d(x, s.y_in, z) * in);
    loop.swing.push_back(swing);
  }
  return loop;
}

}  // namespace blaberus::ik
