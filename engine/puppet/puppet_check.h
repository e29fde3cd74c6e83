#pragma once
// Whether a puppet file may move the robot: every target inside the model's active ROM (plus a
// stated margin), and every joint's largest step between two rows, times the rate, within a
// joint speed limit (a target the muscles cannot follow leaves the joint far behind and then
// swings it through at whatever speed the air gives). `blaberus puppet check` prints it; every
// playback and `blaberus validate` run it first, so a file that fails never opens a valve.
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "common/errors.h"
#include "model/model.h"
#include "puppet/puppet_file.h"

namespace blaberus::puppet {

struct CheckLimits {
  double rom_margin = 0;       // [rad] a target may be this far beyond the active ROM
  double max_joint_speed = 0;  // [rad/s]
};

inline constexpr std::size_t kNoRow = std::numeric_limits<std::size_t>::max();

struct JointCheck {
  std::size_t joint = 0;           // model order
  double min = 0, max = 0;         // [rad] the file's range
  double rom_min = 0, rom_max = 0; // [rad] the active ROM
  double peak_speed = 0;           // [rad/s] the largest step between rows times the rate
  std::size_t peak_row = 0;        // the row that step ends at
  std::size_t first_out = kNoRow;  // the first row outside ROM + margin
  std::size_t rows_out = 0;
  std::size_t first_fast = kNoRow; // the first row whose step from the row before is too fast
  std::size_t steps_fast = 0;
  bool ok() const { return rows_out == 0 && steps_fast == 0; }
};

struct PuppetCheck {
  CheckLimits limits;
  std::string rom_set;             // the model's active ROM set
  std::vector<JointCheck> joints;  // model order
  bool ok() const;
};

// Checks every row of `p` (read for `model`, so its joints are the model's) against the limits.
PuppetCheck check_puppet(const PuppetFile& p, const model::Model& model, const CheckLimits& limits);

// One diagnostic per failed joint and limit, at the offending cell of the file: the row, its
// time, the joint, the value and the limit. `key` names the scenario key whose limit it is
// ("walking.puppet"; the messages name its rom_margin and max_joint_speed).
std::vector<Diagnostic> check_diagnostics(const PuppetFile& p, const PuppetCheck& c, const std::string& key);

// A table for a person: per joint the file's range, the ROM, the peak speed and the verdict.
std::string check_report(const PuppetFile& p, const PuppetCheck& c);

}  // namespace blaberus::puppet
