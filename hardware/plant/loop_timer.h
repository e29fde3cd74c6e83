#pragma once
// The real-time loop's clock: absolute deadlines on CLOCK_MONOTONIC (clock_nanosleep with
// TIMER_ABSTIME, so a late wake-up does not push every later cycle back), per-cycle timing kept
// in memory allocated before the run, and the process's scheduling (SCHED_FIFO, mlockall) when
// it is permitted.
#include <cstdint>
#include <ctime>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace blaberus::hardware {

// Asks for SCHED_FIFO at `priority` on the calling thread and mlockall(MCL_CURRENT|MCL_FUTURE).
// Returns "" or one warning sentence for what was not permitted (the loop then runs under normal
// scheduling, which is what an unprivileged user or a container gets).
std::string enter_realtime(bool fifo, int priority, bool lock_memory);

struct LoopTiming {
  std::uint64_t cycles = 0, overruns = 0, skipped = 0;
  double period_p50 = 0, period_p99 = 0, period_max = 0, period_min = 0;  // [s] between wake-ups
  double late_p50 = 0, late_p99 = 0, late_max = 0;                        // [s] wake-up after its deadline
  double work_p50 = 0, work_p99 = 0, work_max = 0;                        // [s] from wake-up to the next wait
  nlohmann::json json(double nominal_period) const;
};

class LoopTimer {
 public:
  // period [s]; `expected_cycles` sizes the sample buffers (beyond it the oldest are overwritten).
  LoopTimer(double period, std::size_t expected_cycles);

  void start();  // the first deadline is one period from now
  // Sleeps until the next deadline. A cycle whose work ran past its deadline is an overrun; when
  // a whole period or more was missed, the missed deadlines are skipped (counted) rather than
  // run back to back.
  void wait_next();
  double elapsed() const;  // [s] since start()
  double since(const timespec& t) const;  // [s] from t to now
  const timespec& last_wake() const { return wake_; }

  LoopTiming timing() const;

 private:
  std::int64_t period_ns_;
  timespec start_{}, next_{}, wake_{};
  bool started_ = false, have_wake_ = false;
  std::vector<double> period_, late_, work_;
  std::size_t samples_ = 0;
  std::uint64_t cycles_ = 0, overruns_ = 0, skipped_ = 0;
};

}  // namespace blaberus::hardware
