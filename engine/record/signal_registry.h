#pragma once
// A registry of named signals, like IHMC's YoVariables: every controller quantity worth looking
// at is registered once by name and unit, set on the hot path by a small integer id, and sampled
// into rows that attached writers store (signals.csv, signals.h5).
//
//   SignalRegistry reg;
//   const SignalId q = reg.add("leg.RF.alpha.q", "rad");
//   reg.attach(std::make_unique<WriterThread>(...));   // writers, see writer_thread.h
//   reg.freeze();
//   loop: reg.set(q, angle); reg.sample(tick, tick * dt);
//   reg.close();                                        // final files; without it: .partial
#include <cassert>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "record/row_writer.h"

namespace blaberus::record {

struct SignalId {
  std::uint32_t index = UINT32_MAX;
  bool valid() const { return index != UINT32_MAX; }
  friend bool operator==(SignalId, SignalId) = default;
};

class SignalRegistry {
 public:
  SignalRegistry() = default;
  SignalRegistry(const SignalRegistry&) = delete;
  SignalRegistry& operator=(const SignalRegistry&) = delete;
  ~SignalRegistry();

  // Registers a signal (before freeze()). Throws InputError naming the signal when the name is
  // malformed or taken, the unit is malformed, decimation < 1, or the name is also a group of
  // another signal ("leg.RF" next to "leg.RF.alpha.q": HDF5 and globs need a clean tree).
  SignalId add(std::string name, std::string unit, int decimation = 1, std::string description = {});

  // Writers receive every row; the registry owns them. Attached after freeze(), a writer is
  // opened at once. Returns the writer so its statistics stay reachable.
  template <class W>
  W& attach(std::unique_ptr<W> writer) {
    W& ref = *writer;
    attach_writer(std::move(writer));
    return ref;
  }

  // Ends registration, preallocates, and opens the attached writers.
  void freeze();
  bool frozen() const { return frozen_; }

  // Hot path: O(1), no allocation, no locking. A signal never set reads NaN, so a forgotten
  // set() shows up as a gap in a plot rather than as a plausible zero.
  void set(SignalId id, double value) noexcept {
    assert(id.index < values_.size());
    values_[id.index] = value;
  }
  double get(SignalId id) const noexcept {
    assert(id.index < values_.size());
    return values_[id.index];
  }

  // Snapshots the current values for the signals whose decimation divides `tick` and hands the
  // row to the writers; a tick where no signal is due produces no row. Ticks and times must
  // increase strictly (one row per instant, so readers can rely on sorted time).
  void sample(std::int64_t tick, double time_s);

  // Closes every writer (flush, join threads, rename .partial files). Idempotent. If a writer
  // fails, the others are still closed and the first error is rethrown.
  void close();

  std::size_t size() const { return signals_.size(); }
  const std::vector<SignalInfo>& signals() const { return signals_; }
  const SignalInfo& info(SignalId id) const { return signals_.at(id.index); }
  std::int64_t rows_sampled() const { return rows_; }

  std::optional<SignalId> find(std::string_view name) const;
  // As find(), but an unknown name throws InputError with a "did you mean" hint.
  SignalId at(std::string_view name) const;
  // Signals matching a glob ('*' inside a part, '**' across parts), in registration order.
  // A malformed pattern throws InputError; no match returns an empty list.
  std::vector<SignalId> match(std::string_view pattern) const;

 private:
  void attach_writer(std::unique_ptr<RowWriter> writer);

  std::vector<SignalInfo> signals_;
  std::vector<double> values_;
  std::map<std::string, std::uint32_t, std::less<>> by_name_;
  std::vector<int> decimations_;  // distinct, ascending; filled by freeze()
  std::vector<std::unique_ptr<RowWriter>> writers_;
  bool frozen_ = false;
  bool closed_ = false;
  bool any_tick_ = false;
  std::int64_t last_tick_ = 0;
  double last_time_ = 0.0;
  std::int64_t rows_ = 0;
};

}  // namespace blaberus::record
