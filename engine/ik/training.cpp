#include "ik/training.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <unsupported/Eigen/LevenbergMarquardt>

#include "common/errors.h"

namespace blaberus::ik {
namespace {

// Residuals of the normalised network outputs over the training samples, with the exact
// Jacobian of the two-layer network (backpropagation, row by row).
struct NetworkResiduals : Eigen::DenseFunctor<double> {
  NetworkResiduals(Network& shape, const Eigen::MatrixXd& xn, const Eigen::MatrixXd& yn)
      : DenseFunctor(shape.parameter_count(), static_cast<int>(xn.rows() * yn.cols())), net(shape), x(xn), y(yn) {}

  int operator()(const Eigen::VectorXd& p, Eigen::VectorXd& fvec) const {
    net.set_parameters(p);
    const int outs = net.outputs();
    for (Eigen::Index s = 0; s < x.rows(); ++s) {
      const Eigen::VectorXd h = sigmoid(net.w1 * x.row(s).transpose() + net.b1);
      fvec.segment(s * outs, outs) = net.w2 * h + net.b2 - y.row(s).transpose();
    }
    return 0;
  }

  int df(const Eigen::VectorXd& p, Eigen::MatrixXd& jac) const {
    net.set_parameters(p);
    const int hid = net.hidden(), outs = net.outputs();
    const Eigen::Index w1_at = 0, b1_at = 3 * hid, w2_at = 4 * hid, b2_at = 4 * hid + outs * hid;
    jac.setZero();
    for (Eigen::Index s = 0; s < x.rows(); ++s) {
      const Eigen::Vector3d xs = x.row(s).transpose();
      const Eigen::VectorXd h = sigmoid(net.w1 * xs + net.b1);
      const Eigen::VectorXd dh = h.cwiseProduct(Eigen::VectorXd::Ones(hid) - h);
      for (int k = 0; k < outs; ++k) {
        const Eigen::Index row = s * outs + k;
        for (int j = 0; j < hid; ++j) {
          const double g = net.w2(k, j) * dh(j);
          for (int i = 0; i < 3; ++i) jac(row, w1_at + 3 * j + i) = g * xs(i);
          jac(row, b1_at + j) = g;
          jac(row, w2_at + k * hid + j) = h(j);
        }
        jac(row, b2_at + k) = 1.0;
      }
    }
    return 0;
  }

  static Eigen::VectorXd sigmoid(const Eigen::VectorXd& a) { return (1.0 + (-a.array()).exp()).inverse().matrix(); }

  Network& net;
  const Eigen::MatrixXd& x;
  const Eigen::MatrixXd& y;
};

double rmse(const Network& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& y, Eigen::VectorXd* max_abs = nullptr) {
  if (x.rows() == 0) return 0.0;
  double sum = 0.0;
  if (max_abs) *max_abs = Eigen::VectorXd::Zero(y.cols());
  for (Eigen::Index s = 0; s < x.rows(); ++s) {
    const Eigen::VectorXd e = net.evaluate(x.row(s).transpose()) - y.row(s).transpose();
    sum += e.squaredNorm();
    if (max_abs) *max_abs = max_abs->cwiseMax(e.cwiseAbs());
  }
  return std::sqrt(sum / static_cast<double>(x.rows() * y.cols()));
}

// Scale and centre each column to [-1, 1] over the training data.
void fit_normalisation(const Eigen::MatrixXd& x, const Eigen::MatrixXd& y, Network& net) {
  const Eigen::VectorXd xmin = x.colwise().minCoeff(), xmax = x.colwise().maxCoeff();
  const Eigen::VectorXd ymin = y.colwise().minCoeff(), ymax = y.colwise().maxCoeff();
  net.in_center = 0.5 * (xmin + xmax);
  net.in_scale = (0.5 * (xmax - xmin)).cwiseMax(1e-9);
  net.out_center = 0.5 * (ymin + ymax);
  net.out_scale = (0.5 * (ymax - ymin)).cwiseMax(1e-9);
}

// Nguyen-Widrow initialisation (MATLAB's default for sigmoid layers): hidden units spread over
// the normalised input range.
void initialise(Network& net, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int hid = net.hidden();
  const double beta = 0.7 * std::pow(static_cast<double>(hid), 1.0 / 3.0);
  for (int j = 0; j < hid; ++j) {
    Eigen::Vector3d w(u(rng), u(rng), u(rng));
    w *= beta / std::max(w.norm(), 1e-9);
    net.w1.row(j) = w.transpose();
    net.b1(j) = beta * u(rng);
  }
  for (Eigen::Index i = 0; i < net.w2.size(); ++i) net.w2.data()[i] = 0.5 * u(rng);
  for (Eigen::Index i = 0; i < net.b2.size(); ++i) net.b2(i) = 0.1 * u(rng);
}

}  // namespace

TrainingResult train_network(const Eigen::MatrixXd& x, const Eigen::MatrixXd& y, const TrainingOptions& opts,
                             const std::atomic<bool>* stop, const std::function<void(int, int)>& progress) {
  if (x.cols() != 3 || x.rows() != y.rows()) throw InputError("training data: inputs must be N x 3 and match the targets");
  if (opts.hidden < 1 || opts.hidden > kMaxHidden)
    throw InputError("hidden layer size must be 1.." + std::to_string(kMaxHidden));
  std::mt19937_64 rng(opts.seed);

  // Held-out validation samples, chosen at random with the fixed seed.
  std::vector<Eigen::Index> order(static_cast<std::size_t>(x.rows()));
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  const auto n_val = static_cast<Eigen::Index>(std::floor(opts.validation_fraction * static_cast<double>(x.rows())));
  const Eigen::Index n_train = x.rows() - n_val;
  Network shape = Network::shaped(opts.hidden, static_cast<int>(y.cols()));
  if (n_train < shape.parameter_count() / static_cast<int>(y.cols()) + 1)
    throw InputError("training data: " + std::to_string(n_train) + " samples are too few for a network with " +
                     std::to_string(shape.parameter_count()) + " parameters");
  Eigen::MatrixXd xt(n_train, 3), yt(n_train, y.cols()), xv(n_val, 3), yv(n_val, y.cols());
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const Eigen::Index s = order[static_cast<std::size_t>(i)];
    if (i < n_train) {
      xt.row(i) = x.row(s);
      yt.row(i) = y.row(s);
    } else {
      xv.row(i - n_train) = x.row(s);
      yv.row(i - n_train) = y.row(s);
    }
  }
  fit_normalisation(xt, yt, shape);
  auto normalise = [&](const Eigen::MatrixXd& in, const Eigen::VectorXd& c, const Eigen::VectorXd& sc) {
    Eigen::MatrixXd out = in;
    for (Eigen::Index r = 0; r < in.rows(); ++r) out.row(r) = (in.row(r).transpose() - c).cwiseQuotient(sc).transpose();
    return out;
  };
  const Eigen::MatrixXd xtn = normalise(xt, shape.in_center, shape.in_scale);
  const Eigen::MatrixXd ytn = normalise(yt, shape.out_center, shape.out_scale);

  TrainingResult best;
  double best_score = INFINITY;
  const int total = opts.max_iterations * std::max(opts.restarts, 1);
  for (int start = 0; start < std::max(opts.restarts, 1); ++start) {
    Network net = shape;
    initialise(net, rng);
    NetworkResiduals f(net, xtn, ytn);
    Eigen::LevenbergMarquardt<NetworkResiduals> lm(f);
    lm.setMaxfev(1000000);
    lm.setFtol(1e-14);
    lm.setXtol(1e-14);
    Eigen::VectorXd p = net.parameters();
    Eigen::VectorXd best_p = p;
    double best_val = INFINITY;
    int fails = 0, it = 0;
    auto status = lm.minimizeInit(p);
    while (status != Eigen::LevenbergMarquardtSpace::ImproperInputParameters && it < opts.max_iterations) {
      if (stop && stop->load()) break;
      status = lm.minimizeOneStep(p);
      ++it;
      net.set_parameters(p);
      // Validation error decides when to stop (MATLAB trainlm's early stopping); with no
      // validation set, the training error does.
      const double val = n_val > 0 ? rmse(net, xv, yv) : rmse(net, xt, yt);
      if (val < best_val) {
        best_val = val;
        best_p = p;
        fails = 0;
      } else if (++fails >= opts.max_validation_fails) {
        break;
      }
      if (progress) progress(start * opts.max_iterations + it, total);
      if (status != Eigen::LevenbergMarquardtSpace::Running) break;
    }
    net.set_parameters(best_p);
    if (best_val < best_score) {
      best_score = best_val;
      best.network = net;
      best.iterations = it;
    }
  }
  best.train_rmse = rmse(best.network, xt, yt);
  best.validation_rmse = rmse(best.network, xv, yv, &best.validation_max_abs);
  best.train_samples = static_cast<int>(n_train);
  best.validation_samples = static_cast<int>(n_val);
  return best;
}

}  // namespace blaberus::ik
