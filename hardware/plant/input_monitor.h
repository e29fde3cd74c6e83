#pragma once
// Plausibility of every input channel, checked on each fresh scan, and the fusion of a joint's
// two angle channels. A channel is implausible when it sits at its end counts for longer than
// saturated_for (an angle channel at 0 or full while the other side of its joint does not read
// the mirrored end: disconnected or shorted; a pressure channel at 0, below what a vented line
// reads), or, for an angle channel, when it has not changed
// for stuck_for while its partner on the other side of the same joint moved by
// stuck_partner_counts (a sensor frozen on a moving joint). Any implausible channel stops the run.
//
// Fusion (stated method): the two sides' angles are averaged, which also cancels the part of the
// mounts' hysteresis that is opposite on the two sides; where they differ by more than the
// disagreement tolerance the joint's disagreement flag is set (and counted), and the average is
// still used.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "plant/calibration.h"
#include "plant/channel_map.h"

namespace blaberus::hardware {

struct PlausibilitySettings {
  double saturated_for = 0.05;  // [s]
  double stuck_for = 0.5;       // [s]
  int stuck_partner_counts = 8;
  double disagreement = 0.1;    // [rad]
};

enum ChannelFlag : std::uint8_t { kSaturated = 1, kStuck = 2 };

class InputMonitor {
 public:
  InputMonitor(const ChannelMap& map, const ChannelCalibration& cal, PlausibilitySettings s);

  // A fresh scan at time t [s]. Returns "" or a sentence naming the first implausible channel.
  std::string check(std::span<const std::uint16_t> counts, double t);

  // Fused angle of `joint` from the scan [rad]; sets the joint's disagreement flag.
  double fused_angle(int joint, std::span<const std::uint16_t> counts);

  const std::vector<std::uint8_t>& flags() const { return flags_; }          // per input channel
  const std::vector<std::uint8_t>& disagree() const { return disagree_; }    // per joint
  std::uint64_t disagreements() const { return disagreements_; }             // joint-scans with the flag set

 private:
  struct Track {
    int last = -1;
    double since_change = 0, saturated_since = -1;
    int partner_moved = 0;  // counts the partner moved since this channel last changed
  };
  const ChannelMap& map_;
  const ChannelCalibration& cal_;
  PlausibilitySettings s_;
  std::vector<Track> tracks_;
  std::vector<int> partner_;  // per input channel: the other angle channel of its joint, -1
  std::vector<std::uint8_t> flags_, disagree_;
  std::uint64_t disagreements_ = 0;
};

}  // namespace blaberus::hardware
