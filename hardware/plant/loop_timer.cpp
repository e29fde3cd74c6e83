#include "plant/loop_timer.h"

#include <fmt/format.h>
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace blaberus::hardware {
namespace {

constexpr std::int64_t kNs = 1'000'000'000;

std::int64_t ns(const timespec& t) { return static_cast<std::int64_t>(t.tv_sec) * kNs + t.tv_nsec; }
timespec from_ns(std::int64_t v) { return timespec{static_cast<time_t>(v / kNs), static_cast<long>(v % kNs)}; }
timespec now() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kUnderAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kUnderAddressSanitizer = true;
#else
constexpr bool kUnderAddressSanitizer = false;
#endif
#else
constexpr bool kUnderAddressSanitizer = false;
#endif

std::string enter_realtime(bool fifo, int priority, bool lock_memory) {
  std::string warn;
  // AddressSanitizer maps terabytes of shadow memory: locking all of it is not an option.
  if (lock_memory && kUnderAddressSanitizer) warn += "memory is not locked under AddressSanitizer";
  else if (lock_memory && mlockall(MCL_CURRENT | MCL_FUTURE) != 0)
    warn += fmt::format("mlockall is not permitted ({}), so a page fault can stall the loop", std::strerror(errno));
  if (fifo) {
    sched_param sp{};
    sp.sched_priority = priority;
    if (const int e = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp); e != 0)
      warn += fmt::format("{}SCHED_FIFO is not permitted ({}), so the loop runs under normal scheduling", warn.empty() ? "" : "; ", std::strerror(e));
  }
  return warn.empty() ? warn : warn + " (run as root or grant CAP_SYS_NICE and CAP_IPC_LOCK, or an rtprio/memlock limit)";
}

nlohmann::json LoopTiming::json(double nominal) const {
  const auto us = [](double s) { return s * 1e6; };
  return {{"nominal_period_us", us(nominal)}, {"cycles", cycles}, {"overruns", overruns}, {"skipped_deadlines", skipped},
          {"period_us", {{"min", us(period_min)}, {"p50", us(period_p50)}, {"p99", us(period_p99)}, {"max", us(period_max)}}},
          {"jitter_us", {{"p50", us(late_p50)}, {"p99", us(late_p99)}, {"max", us(late_max)}}},
          {"work_us", {{"p50", us(work_p50)}, {"p99", us(work_p99)}, {"max", us(work_max)}}}};
}

LoopTimer::LoopTimer(double period, std::size_t expected_cycles) : period_ns_(std::max<std::int64_t>(1, static_cast<std::int64_t>(period * 1e9 + 0.5))) {
  const std::size_t n = std::clamp<std::size_t>(expected_cycles, 16, 4'000'000);
  period_.assign(n, 0);
  late_.assign(n, 0);
  work_.assign(n, 0);
}

void LoopTimer::start() {
  start_ = now();
  next_ = from_ns(ns(start_) + period_ns_);
  started_ = true;
  have_wake_ = false;
}

void LoopTimer::wait_next() {
  if (!started_) start();
  const timespec before = now();
  const std::size_t slot = samples_ % period_.size();
  if (have_wake_) work_[slot] = static_cast<double>(ns(before) - ns(wake_)) * 1e-9;
  if (ns(before) > ns(next_)) {
    ++overruns_;
    const std::int64_t missed = (ns(before) - ns(next_)) / period_ns_;
    if (missed > 0) {
      skipped_ += static_cast<std::uint64_t>(missed);
      next_ = from_ns(ns(next_) + missed * period_ns_);
    }
  }
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next_, nullptr) == EINTR) {
  }
  const timespec woke = now();
  late_[slot] = static_cast<double>(std::max<std::int64_t>(0, ns(woke) - ns(next_))) * 1e-9;
  period_[slot] = have_wake_ ? static_cast<double>(ns(woke) - ns(wake_)) * 1e-9 : static_cast<double>(period_ns_) * 1e-9;
  wake_ = woke;
  have_wake_ = true;
  ++samples_;
  ++cycles_;
  next_ = from_ns(ns(next_) + period_ns_);
}

double LoopTimer::elapsed() const { return since(start_); }
double LoopTimer::since(const timespec& t) const { return static_cast<double>(ns(now()) - ns(t)) * 1e-9; }

LoopTiming LoopTimer::timing() const {
  LoopTiming t;
  t.cycles = cycles_;
  t.overruns = overruns_;
  t.skipped = skipped_;
  const std::size_t n = std::min(samples_, period_.size());
  // The first cycle has no previous wake-up and no measured work: leave it out.
  const auto take = [&](const std::vector<double>& v, std::size_t from) { return std::vector<double>(v.begin() + static_cast<std::ptrdiff_t>(std::min(from, n)), v.begin() + static_cast<std::ptrdiff_t>(n)); };
  const auto p = take(period_, 1), l = take(late_, 0), w = take(work_, 1);
  if (!p.empty()) {
    t.period_p50 = quantile(p, 0.5), t.period_p99 = quantile(p, 0.99);
    t.period_max = *std::max_element(p.begin(), p.end()), t.period_min = *std::min_element(p.begin(), p.end());
  }
  if (!l.empty()) t.late_p50 = quantile(l, 0.5), t.late_p99 = quantile(l, 0.99), t.late_max = *std::max_element(l.begin(), l.end());
  if (!w.empty()) t.work_p50 = quantile(w, 0.5), t.work_p99 = quantile(w, 0.99), t.work_max = *std::max_element(w.begin(), w.end());
  return t;
}

}  // namespace blaberus::hardware
