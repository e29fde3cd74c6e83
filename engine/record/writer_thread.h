#pragma once
// Moves disk writes off the control loop: rows are copied into a preallocated bounded ring and a
// background thread hands them to the real writers (CSV, HDF5). When the ring is full, write()
// either blocks until there is room (the default, for simulation: no row is ever lost) or drops
// the row and counts it (for a real-time loop that must not wait on a disk). Both are counted,
// so a run can report that its disk was too slow.
//
//   std::vector<std::unique_ptr<RowWriter>> sinks;
//   sinks.push_back(std::make_unique<CsvWriter>(dir / "signals.csv"));
//   auto& writer = registry.attach(std::make_unique<WriterThread>(std::move(sinks)));
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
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

  mutable std::mutex mutex_;
  std::condition_variable not_empty_, not_full_;
  std::uint64_t head_ = 0;  // rows pushed
  std::uint64_t tail_ = 0;  // rows handed to the inner writers
  bool stopping_ = false;
  std::exception_ptr failure_;
  Stats stats_;
  std::thread thread_;
  bool opened_ = false;
  bool closed_ = false;
};

}  // namespace blaberus::record
