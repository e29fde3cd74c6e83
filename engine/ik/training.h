#pragma once
// Training of the IK network on MMP solutions, by Levenberg-Marquardt (what the seed's MATLAB
// training did), with Eigen's own Levenberg-Marquardt module doing the optimisation.
#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <functional>

#include "ik/network.h"

namespace blaberus::ik {

struct TrainingOptions {
  int hidden = 12;
  std::uint64_t seed = 1;
  double validation_fraction = 0.15;  // held out at random (fixed seed), never trained on
  int max_iterations = 400;           // LM iterations
  int max_validation_fails = 25;      // stop after this many iterations without a better validation error
  int restarts = 1;                   // independent initialisations; the best validation error wins
};

struct TrainingResult {
  Network network;
  int iterations = 0;                 // of the winning start
  double train_rmse = 0.0;            // in output units (e.g. rad), over all outputs
  double validation_rmse = 0.0;
  Eigen::VectorXd validation_max_abs; // per output
  int train_samples = 0, validation_samples = 0;
};

// x: N x 3 inputs, y: N x outputs targets (any units; the network normalises both).
// `stop` is polled between iterations; `progress(iteration, total)` may be empty.
TrainingResult train_network(const Eigen::MatrixXd& x, const Eigen::MatrixXd& y, const TrainingOptions& opts,
                             const std::atomic<bool>* stop = nullptr,
                             const std::function<void(int, int)>& progress = {});

}  // namespace blaberus::ik
