#pragma once
// The table of every channel that hw check prints once and hw monitor redraws: per joint its two
// angle channels (degrees, engine convention, and the raw count), the fused angle against the
// soft limits, both line pressures (psi gauge and count), the duties sent, and the flags of the
// safety layer's plausibility checks.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "plant/hardware_plant.h"

namespace blaberus::cli {

// Per input channel, what a window of scans found (OR of InputMonitor's flags).
struct ChannelFindings {
  std::vector<std::uint8_t> flags;      // per input channel: hardware::kSaturated | kStuck
  std::vector<std::uint64_t> disagree;  // per joint: scans with the two sides apart
  std::uint64_t scans = 0;

  explicit ChannelFindings(const hardware::HardwarePlant& p);
  void add_scan(const hardware::HardwarePlant& p);
  // A joint whose sides disagreed in more than half the scans (a side miscalibrated or loose).
  bool disagrees(int joint) const { return scans > 0 && 2 * disagree[static_cast<std::size_t>(joint)] > scans; }
  // "RF.beta.angle.a saturated", ... for every implausible channel and disagreeing joint.
  std::vector<std::string> problems(const hardware::HardwarePlant& p) const;
};

struct ChannelTableOptions {
  bool duties = true;  // a column of the four duties sent per joint
};

// `counts`: the counts to show per input channel (the newest scan, or a window's mean).
std::string channel_table(const hardware::HardwarePlant& p, std::span<const double> counts, const ChannelFindings& findings, ChannelTableOptions o);

}  // namespace blaberus::cli
