#include "record/writer_thread.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>

#include "common/errors.h"

namespace blaberus::record {
namespace {
// Slots are released in small batches so a full ring frees up while a long batch is written.
constexpr std::uint64_t kReleaseEvery = 64;
// The consumer polls an empty ring at this interval (the producer never signals: no system call
// on the control loop); a ring of 4096 rows at 1 kHz holds 4 s, far more than one poll.
constexpr auto kIdlePoll = std::chrono::microseconds(500);
}  // namespace

std::string_view to_string(RingFull r) { return r == RingFull::Drop ? "drop" : "block"; }

WriterThread::WriterThread(std::vector<std::unique_ptr<RowWriter>> writers, std::size_t capacity_rows, RingFull when_full)
    : writers_(std::move(writers)), capacity_(capacity_rows), when_full_(when_full) {
  if (capacity_ == 0) throw std::invalid_argument("WriterThread: capacity must be at least 1 row");
  for (const auto& w : writers_)
    if (!w) throw std::invalid_argument("WriterThread: null writer");
}

WriterThread::~WriterThread() {
  if (thread_.joinable()) {
    stopping_.store(true, std::memory_order_release);
    thread_.join();
  }
}

void WriterThread::open(const std::vector<SignalInfo>& signals) {
  if (opened_) throw std::logic_error("WriterThread::open called twice");
  for (auto& w : writers_) w->open(signals);
  width_ = signals.size();
  values_.assign(capacity_ * width_, 0.0);
  ticks_.assign(capacity_, 0);
  times_.assign(capacity_, 0.0);
  gaps_.reserve(kMaxGaps);
  opened_ = true;
  thread_ = std::thread([this] { run(); });
}

void WriterThread::rethrow_failure() const {
  try {
    std::rethrow_exception(failure_);
  } catch (const std::exception& e) {
    throw RunError(std::string("writing signals failed: ") + e.what());
  } catch (...) {
    throw RunError("writing signals failed");
  }
}

void WriterThread::write(const RowView& row) {
  if (!opened_ || closed_) throw std::logic_error("WriterThread::write outside open()..close()");
  if (row.values.size() != width_) throw std::invalid_argument("WriterThread::write: row width changed");
  if (failed_.load(std::memory_order_acquire)) rethrow_failure();
  const std::uint64_t head = head_.load(std::memory_order_relaxed);
  if (head - tail_.load(std::memory_order_acquire) == capacity_) {
    if (when_full_ == RingFull::Drop) {
      ++dropped_;
      // A run of drops is one gap after the last row that got in.
      if (!in_gap_) {
        in_gap_ = true;
        gap_open_ = gaps_.size() < kMaxGaps;
        if (gap_open_) gaps_.push_back({last_tick_, 0});
      }
      if (gap_open_) ++gaps_.back().rows;
      return;
    }
    ++blocked_;
    while (head - tail_.load(std::memory_order_acquire) == capacity_) {
      if (failed_.load(std::memory_order_acquire)) rethrow_failure();
      std::this_thread::sleep_for(std::chrono::microseconds(50));
    }
  }
  // The slot at head is free (the consumer is past it) and only this thread writes it.
  const std::size_t slot = head % capacity_;
  std::copy(row.values.begin(), row.values.end(), values_.begin() + static_cast<std::ptrdiff_t>(slot * width_));
  ticks_[slot] = row.tick;
  times_[slot] = row.time_s;
  head_.store(head + 1, std::memory_order_release);
  max_queued_ = std::max<std::size_t>(max_queued_, head + 1 - tail_.load(std::memory_order_relaxed));
  last_tick_ = row.tick;
  in_gap_ = false;
}

void WriterThread::run() {
  while (true) {
    const std::uint64_t tail = tail_.load(std::memory_order_relaxed);
    const std::uint64_t head = head_.load(std::memory_order_acquire);
    if (head == tail) {
      if (stopping_.load(std::memory_order_acquire) && head_.load(std::memory_order_acquire) == tail) return;  // stopping and drained
      std::this_thread::sleep_for(kIdlePoll);
      continue;
    }
    const std::uint64_t end = std::min(head, tail + kReleaseEvery);
    try {
      for (std::uint64_t i = tail; i < end; ++i) {
        const std::size_t slot = i % capacity_;
        const RowView view{ticks_[slot], times_[slot], std::span<const double>(values_.data() + slot * width_, width_)};
        for (auto& w : writers_) w->write(view);
      }
    } catch (...) {
      failure_ = std::current_exception();
      failed_.store(true, std::memory_order_release);  // a waiting producer learns of it, not waits forever
      return;
    }
    rows_written_.fetch_add(end - tail, std::memory_order_relaxed);
    tail_.store(end, std::memory_order_release);
  }
}

void WriterThread::close() {
  if (closed_) return;
  closed_ = true;
  if (thread_.joinable()) {
    stopping_.store(true, std::memory_order_release);
    thread_.join();
  }
  if (failed_.load()) rethrow_failure();  // inner writers stay unclosed: their files remain .partial
  if (!opened_) return;
  std::exception_ptr first;
  for (auto& w : writers_) {
    try {
      w->close();
    } catch (...) {
      if (!first) first = std::current_exception();
    }
  }
  if (first) std::rethrow_exception(first);
}

WriterThread::Stats WriterThread::stats() const {
  // Producer fields are read from the producer's thread (or after close()).
  Stats s;
  s.rows_written = rows_written_.load(std::memory_order_relaxed);
  s.blocked = blocked_;
  s.dropped = dropped_;
  s.max_queued = max_queued_;
  return s;
}

std::vector<WriterThread::Gap> WriterThread::gaps() const { return gaps_; }

}  // namespace blaberus::record
