#pragma once
// The seed's three-layer inverse-kinematics network (section 3.3, equations 19-22): foot
// position in, a sigmoid hidden layer, joint angles out (linear). Inputs and outputs are
// normalised (x_n = (x - in_center) / in_scale, y = out_center + out_scale * z), so one network
// works in any units; the seed's printed networks have centre 0 and scale 1.
#include <Eigen/Core>

namespace blaberus::ik {

inline constexpr int kMaxHidden = 64;
using HiddenVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxHidden, 1>;
using OutputVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 8, 1>;

struct Network {
  Eigen::MatrixXd w1;  // hidden x 3   (equation 20)
  Eigen::VectorXd b1;  // hidden
  Eigen::MatrixXd w2;  // outputs x hidden (equation 22)
  Eigen::VectorXd b2;  // outputs
  Eigen::Vector3d in_center = Eigen::Vector3d::Zero(), in_scale = Eigen::Vector3d::Ones();
  Eigen::VectorXd out_center, out_scale;

  int inputs() const { return static_cast<int>(w1.cols()); }
  int hidden() const { return static_cast<int>(w1.rows()); }
  int outputs() const { return static_cast<int>(w2.rows()); }

  // Allocation-free forward pass (the online path).
  OutputVector evaluate(const Eigen::Vector3d& x) const;

  // Number of trainable parameters and their flat order (w1 row-major, b1, w2 row-major, b2),
  // shared by the trainer and its tests.
  int parameter_count() const;
  Eigen::VectorXd parameters() const;
  void set_parameters(const Eigen::VectorXd& p);

  // Empty network of the given shape, identity normalisation.
  static Network shaped(int hidden, int outputs);
};

}  // namespace blaberus::ik
