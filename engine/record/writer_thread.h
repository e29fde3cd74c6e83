#pragma once
// Moves disk writes off the control loop: rows are copied into a preallocated bounded ring and a
// background thread hands them to the real writers (CSV, HDF5). The ring is single-producer,
// single-consumer and lock-free: the control loop never takes a lock or makes a system call in
// write(). When the ring is full, write() either waits until there is room (the default, for
// simulation: no row is ever lost) or drops the row and counts it (for a real-time loop that
// must not wait on a disk); each run of dropped rows is kept as a gap (the tick after which rows
// are missing, and how many), so the log says where it has holes.
//
//   std::vector<std::unique_ptr<RowWriter>> sinks;
//   sinks.push_back(std::make_unique<CsvWriter>(dir / "signals.csv"));
//   auto& writer = registry.attach(std::make_unique<WriterThread>(std::move(sinks)));
#include <atomic>
#include <cstdint>
#include <exception>
#include <memory>
#include <string_view>
#include <thread>
#include <vector>

#include "record/row_writer.h"

namespace blaberus::record {

enum class RingFull { Block, Drop };
std::string_view to_string(RingFull r);  // "block" | "drop"

class WriterThread final : public RowWriter {
 public:
  struct Stats {
    std::uint64_t rows_written = 0;  // rows the inner writers have received
    std::uint64_t blocked = 0;       // times write() found the ring full and waited (RingFull::Block)
    std::uint64_t dropped = 0;       // rows not written because the ring was full (RingFull::Drop)
    std::size_t max_queued = 0;      // highest ring fill seen
  };
  struct Gap {
    std::int64_t after_tick = 0;  // the last row written before the gap (-1: none yet)
    std::uint64_t rows = 0;       // rows missing there
  };

  explicit WriterThread(std::vector<std::unique_ptr<RowWriter>> writers, std::size_t capacity_rows = 4096,
                        RingFull when_full = RingFull::Block);
  WriterThread(const WriterThread&) = delete;
  WriterThread& operator=(const WriterThread&) = delete;
  // Without close(): drains the ring, stops the thread, and destroys the inner writers unclosed,
  // so their files stay ".partial".
  ~WriterThread() override;

  // Opens the inner writers on the calling thread (so "cannot create file" surfaces here),
  // allocates the ring, and starts the thread.
  void open(const std::vector<SignalInfo>& signals) override;
  // Copies the row into the ring; no allocation. Called from one thread (the control loop).
  // With the ring full it waits or drops the row, as constructed. Throws RunError once an inner
  // writer has failed.
  void write(const RowView& row) override;
  // Drains the ring, joins the thread, then closes the inner writers (renaming their files).
  void close() override;

  Stats stats() const;
  // The gaps, in order (at most kMaxGaps; further drops are only counted). Call after close().
  std::vector<Gap> gaps() const;
  static constexpr std::size_t kMaxGaps = 1024;

 private:
  void run();
  [[noreturn]] void rethrow_failure() const;

  std::vector<std::unique_ptr<RowWriter>> writers_;
  std::size_t capacity_;
  RingFull when_full_;
  std::size_t width_ = 0;
  std::vector<double> values_;  // capacity_ x width_, slot = counter % capacity_
  std::vector<std::int64_t> ticks_;
  std::vector<double> times_;

  // head_ is written by the producer only, tail_ by the consumer only; each publishes with
  // release and reads the other with acquire.
  std::atomic<std::uint64_t> head_{0};  // rows pushed
  std::atomic<std::uint64_t> tail_{0};  // rows handed to the inner writers
  std::atomic<bool> stopping_{false};
  std::atomic<bool> failed_{false};
  std::exception_ptr failure_;  // set by the consumer before failed_
  // Producer-side statistics; the consumer's rows_written is its own atomic.
  std::uint64_t blocked_ = 0, dropped_ = 0;
  std::size_t max_queued_ = 0;
  std::atomic<std::uint64_t> rows_written_{0};
  std::vector<Gap> gaps_;  // reserved kMaxGaps at open(): no allocation on the loop
  std::int64_t last_tick_ = -1;
  bool in_gap_ = false, gap_open_ = false;
  std::thread thread_;
  bool opened_ = false;
  bool closed_ = false;
};

}  // namespace blaberus::record
