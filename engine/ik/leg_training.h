#pragma once
// One leg type's network from its geometry: MMP on a grid of foot targets, the reachable
// solutions kept, a network trained on them. `blaberus ik train` and the per-geometry network
// cache (ik/network_cache.h) both make networks this way.
#include <atomic>
#include <functional>
#include <string>

#include "ik/grid.h"
#include "ik/training.h"
#include "ik/weights_file.h"

namespace blaberus::ik {

struct LegTrainingSettings {
  GridBox box;
  MmpOptions mmp;
  TrainingOptions training;
  double rom_margin = 10.0 * M_PI / 180.0;  // solutions up to this far outside the ROM are kept [rad]
};

struct LegTraining {
  std::vector<GridPoint> grid;
  std::size_t kept = 0;       // grid solutions trained on (before the validation split)
  TrainingResult trained;
  bool stopped = false;       // `stop` was set: nothing else is meaningful
};

// The seed's hidden-layer sizes per leg type (15 / 12 / 9).
int seed_hidden_size(const std::string& leg_type);

// RunError when fewer than 50 grid targets are reachable (too few to train on).
LegTraining train_leg(const model::LegModel& leg, const LegTrainingSettings& s, const std::atomic<bool>* stop = nullptr,
                      const std::function<void(std::size_t, std::size_t)>& grid_progress = {},
                      const std::function<void(int, int)>& train_progress = {});

// The weights file content of a trained leg: network, joints, ROM set, and how it was made.
NetworkWeights weights_of(const model::LegModel& leg, const std::string& rom_set, const LegTrainingSettings& s, const LegTraining& t);

}  // namespace blaberus::ik
