#include "record/writer_thread.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "common/errors.h"

namespace blaberus::record {
namespace {
// Slots are released in small batches so a full ring frees up while a long batch is written.
constexpr std::uint64_t kReleaseEvery = 64;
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
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    not_empty_.notify_one();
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
  bool was_empty = false;
  {
    std::unique_lock lock(mutex_);
    if (failure_) rethrow_failure();
    if (head_ - tail_ == capacity_ && when_full_ == RingFull::Drop) {
      ++stats_.dropped;
      return;
    }
    if (head_ - tail_ == capacity_) {
      ++stats_.blocked;
      not_full_.wait(lock, [this] { return head_ - tail_ < capacity_ || failure_; });
      if (failure_) rethrow_failure();
    }
    // The slot at head_ is free and only this thread writes it, so copying under the lock is
    // just a short memcpy; it keeps the publication of the row trivially ordered.
    const std::size_t slot = head_ % capacity_;
    std::copy(row.values.begin(), row.values.end(), values_.begin() + static_cast<std::ptrdiff_t>(slot * width_));
    ticks_[slot] = row.tick;
    times_[slot] = row.time_s;
    was_empty = head_ == tail_;
    ++head_;
    stats_.max_queued = std::max<std::size_t>(stats_.max_queued, head_ - tail_);
  }
  // The consumer only sleeps on an empty ring, so only the push into an empty ring must wake it.
  if (was_empty) not_empty_.notify_one();
}

void WriterThread::run() {
  std::unique_lock lock(mutex_);
  while (true) {
    not_empty_.wait(lock, [this] { return head_ != tail_ || stopping_; });
    if (head_ == tail_) return;  // stopping and drained
    const std::uint64_t end = std::min(head_, tail_ + kReleaseEvery);
    const std::uint64_t begin = tail_;
    lock.unlock();
    try {
      for (std::uint64_t i = begin; i < end; ++i) {
        const std::size_t slot = i % capacity_;
        const RowView view{ticks_[slot], times_[slot],
                           std::span<const double>(values_.data() + slot * width_, width_)};
        for (auto& w : writers_) w->write(view);
      }
    } catch (...) {
      lock.lock();
      failure_ = std::current_exception();
      lock.unlock();
      not_full_.notify_all();  // a blocked producer must learn of the failure, not wait forever
      return;
    }
    lock.lock();
    tail_ = end;
    stats_.rows_written += end - begin;
    lock.unlock();
    not_full_.notify_one();
    lock.lock();
  }
}

void WriterThread::close() {
  if (closed_) return;
  closed_ = true;
  if (thread_.joinable()) {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    not_empty_.notify_one();
    thread_.join();
  }
  if (failure_) rethrow_failure();  // inner writers stay unclosed: their files remain .partial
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
  std::lock_guard lock(mutex_);
  return stats_;
}

}  // namespace blaberus::record
