#pragma once
// The contract between the signal registry and whatever stores its rows (CSV, HDF5, a writer
// thread in front of them). Writers see a row only for the duration of write(); they copy what
// they keep.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace blaberus::record {

struct SignalInfo {
  std::string name;    // dot path, "leg.RF.alpha.q"
  std::string unit;    // "rad", "m", "Pa", "1"
  int decimation = 1;  // sampled on ticks divisible by this
  std::string description{};  // what the unit alone does not say ("at standard conditions"); may be empty
};

// True when the signal was sampled on `tick` (its cell in that row holds a value).
inline bool sampled_at(const SignalInfo& s, std::int64_t tick) { return tick % s.decimation == 0; }

// One sampled instant. `values` holds one entry per signal in registration order; entries of
// signals not sampled on this tick (see sampled_at) are meaningless and must not be stored.
struct RowView {
  std::int64_t tick = 0;
  double time_s = 0.0;
  std::span<const double> values;
};

class RowWriter {
 public:
  virtual ~RowWriter() = default;
  // Called once, before the first row, with the frozen list of signals.
  virtual void open(const std::vector<SignalInfo>& signals) = 0;
  virtual void write(const RowView& row) = 0;
  // Flushes and makes the output final (renames "<file>.partial"). A writer destroyed without
  // close() leaves its ".partial" file, so an interrupted run stays visible as such.
  virtual void close() = 0;
};

}  // namespace blaberus::record
