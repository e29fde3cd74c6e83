#pragma once
// The desired foot paths of the seed's network validation (section 3.5.1, figures 27-29), in
// the right-side leg's BC frame: a parabolic swing forward and a straight stance back.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace blaberus::ik {

struct FootLoop {
  std::vector<double> t;               // [s]
  std::vector<Eigen::Vector3d> p;      // [m]
  std::vector<bool> swing;
};

struct SeedPath {
  double y_in;                         // path plane
  double x_start_in, x_end_in;         // swing from start to end (forward)
  double a, b, c;                      // swing z = a x^2 + b x + c [in]
  double stance_z_in() const { return a * x_start_in * x_start_in + b * x_start_in + c; }
};

// front: y = -10, x 0..8, z = -(1/4)x^2 + 2x - 8.8125; middle: y = -12, x -9..-1,
// z = -(1/8)x^2 - (5/4)x - 73/8; rear: y = -10, x -14..-10, z = -(1/2)x^2 - 12x - 78.
SeedPath seed_path(const std::string& leg_type);

// One loop in `period`: swing over the first half (uniform in x), stance back over the second.
// `samples` points in all, the first at t = 0 (swing start); the loop's end is not repeated.
FootLoop sample_loop(const SeedPath& path, int samples, double period);

}  // namespace blaberus::ik
