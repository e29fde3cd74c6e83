#pragma once
// signals.csv: one row per sampled tick, a "time [s]" column then one "name [unit]" column per
// signal in registration order. A signal not sampled on a row (its decimation does not divide
// the tick) has an empty cell. Numbers are printed shortest-round-trip, so reading the file back
// gives the exact doubles the controller had. Written as "<path>.partial", renamed on close().
#include <filesystem>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "common/atomic_file.h"
#include "record/row_writer.h"

namespace blaberus::record {

class CsvWriter final : public RowWriter {
 public:
  explicit CsvWriter(std::filesystem::path path);
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  // Without close(): the buffered rows still reach the .partial (most data for a post-mortem),
  // but the file is not renamed.
  ~CsvWriter() override;

  void open(const std::vector<SignalInfo>& signals) override;  // creates the .partial, writes the header
  void write(const RowView& row) override;
  void close() override;

  const std::filesystem::path& path() const { return path_; }

 private:
  void flush_buffer();

  std::filesystem::path path_;
  std::optional<AtomicOutput> out_;
  std::vector<int> decimation_;
  fmt::memory_buffer buffer_;  // rows are formatted here and written to the stream in blocks
  bool closed_ = false;
};

// The CSV header cell of a signal: "leg.RF.alpha.q [rad]". The reader parses the same form.
std::string csv_header_cell(const SignalInfo& signal);

}  // namespace blaberus::record
