#pragma once
// Networks trained for a leg type's own geometry on first use and kept in a cache folder outside
// the run folders, so a design variant can walk with `ik.method: nn`. An entry is keyed by a
// fingerprint of what decides the weights (the right-side leg's chain, its ROM, the grid, the
// MMP and training settings and seed): the same key gives the same weights, and a changed
// geometry can never get another geometry's network. Parallel workers wanting the same key
// train it once: the first holds a lock while it trains and installs the file atomically; the
// others wait for the lock and load what it wrote.
#include <filesystem>
#include <functional>
#include <string>

#include "ik/leg_training.h"

namespace blaberus::ik {

// Bumped whenever the training code changes what weights a key gives.
inline constexpr int kCacheRevision = 1;

std::string cache_key(const model::LegModel& right_leg, const LegTrainingSettings& s);

struct CachedNetwork {
  NetworkWeights weights;
  std::filesystem::path file;
  std::string key;
  bool trained_now = false;  // false: loaded from the cache
};

// The network of `right_leg`'s type for its geometry: loaded from `folder` when the key is there,
// else trained (MMP grid + Levenberg-Marquardt), installed and returned. `on_training` is called
// before a training starts (to tell the user why a run waits). Throws InputError for a cache
// file that does not load or holds another key, RunError when the leg cannot be trained.
CachedNetwork cached_network(const std::filesystem::path& folder, const model::LegModel& right_leg, const std::string& rom_set,
                             const LegTrainingSettings& s, const std::function<void(const std::string& key)>& on_training = {});

// The default cache folder: $BLABERUS_IK_CACHE, else $XDG_CACHE_HOME/blaberus/ik, else
// ~/.cache/blaberus/ik.
std::filesystem::path default_cache_folder();

}  // namespace blaberus::ik
