#include "ik/network.h"

#include <cmath>

namespace blaberus::ik {

OutputVector Network::evaluate(const Eigen::Vector3d& x) const {
  const Eigen::Vector3d xn = (x - in_center).cwiseQuotient(in_scale);
  HiddenVector h = w1 * xn + b1;
  for (Eigen::Index j = 0; j < h.size(); ++j) h(j) = 1.0 / (1.0 + std::exp(-h(j)));  // equation 19
  OutputVector z = w2 * h + b2;                                                     // equation 21
  return out_center + out_scale.cwiseProduct(z);
}

int Network::parameter_count() const {
  return static_cast<int>(w1.size() + b1.size() + w2.size() + b2.size());
}

Eigen::VectorXd Network::parameters() const {
  Eigen::VectorXd p(parameter_count());
  Eigen::Index k = 0;
  for (Eigen::Index r = 0; r < w1.rows(); ++r)
    for (Eigen::Index c = 0; c < w1.cols(); ++c) p(k++) = w1(r, c);
  for (Eigen::Index r = 0; r < b1.size(); ++r) p(k++) = b1(r);
  for (Eigen::Index r = 0; r < w2.rows(); ++r)
    for (Eigen::Index c = 0; c < w2.cols(); ++c) p(k++) = w2(r, c);
  for (Eigen::Index r = 0; r < b2.size(); ++r) p(k++) = b2(r);
  return p;
}

void Network::set_parameters(const Eigen::VectorXd& p) {
  Eigen::Index k = 0;
  for (Eigen::Index r = 0; r < w1.rows(); ++r)
    for (Eigen::Index c = 0; c < w1.cols(); ++c) w1(r, c) = p(k++);
  for (Eigen::Index r = 0; r < b1.size(); ++r) b1(r) = p(k++);
  for (Eigen::Index r = 0; r < w2.rows(); ++r)
    for (Eigen::Index c = 0; c < w2.cols(); ++c) w2(r, c) = p(k++);
  for (Eigen::Index r = 0; r < b2.size(); ++r) b2(r) = p(k++);
}

Network Network::shaped(int hidden, int outputs) {
  Network n;
  n.w1 = Eigen::MatrixXd::Zero(hidden, 3);
  n.b1 = Eigen::VectorXd::Zero(hidden);
  n.w2 = Eigen::MatrixXd::Zero(outputs, hidden);
  n.b2 = Eigen::VectorXd::Zero(outputs);
  n.out_center = Eigen::VectorXd::Zero(outputs);
  n.out_scale = Eigen::VectorXd::Ones(outputs);
  return n;
}

}  // namespace blaberus::ik
