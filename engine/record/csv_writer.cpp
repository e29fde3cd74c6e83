#include "record/csv_writer.h"

#include <iterator>
#include <stdexcept>

namespace blaberus::record {
namespace {
constexpr std::size_t kFlushBytes = 1 << 16;
}  // namespace

std::string csv_header_cell(const SignalInfo& signal) { return signal.name + " [" + signal.unit + "]"; }

CsvWriter::CsvWriter(std::filesystem::path path) : path_(std::move(path)) {}

CsvWriter::~CsvWriter() {
  if (!out_ || closed_) return;
  try {
    flush_buffer();
  } catch (...) {  // a destructor must not throw; the .partial already says "incomplete"
  }
}

void CsvWriter::open(const std::vector<SignalInfo>& signals) {
  if (out_) throw std::logic_error("CsvWriter::open called twice");
  out_.emplace(path_);
  decimation_.clear();
  auto it = std::back_inserter(buffer_);
  fmt::format_to(it, "time [s]");
  for (const auto& s : signals) {
    fmt::format_to(it, ",{}", csv_header_cell(s));
    decimation_.push_back(s.decimation);
  }
  buffer_.push_back('\n');
  flush_buffer();  // the header is on disk at once: a .partial of a crashed run is still readable
}

void CsvWriter::write(const RowView& row) {
  if (!out_ || closed_) throw std::logic_error("CsvWriter::write outside open()..close()");
  if (row.values.size() != decimation_.size()) throw std::invalid_argument("CsvWriter::write: row width changed");
  auto it = std::back_inserter(buffer_);
  fmt::format_to(it, "{}", row.time_s);
  for (std::size_t i = 0; i < decimation_.size(); ++i) {
    buffer_.push_back(',');
    if (row.tick % decimation_[i] == 0) fmt::format_to(it, "{}", row.values[i]);
  }
  buffer_.push_back('\n');
  if (buffer_.size() >= kFlushBytes) flush_buffer();
}

void CsvWriter::flush_buffer() {
  out_->stream().write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
  buffer_.clear();
}

void CsvWriter::close() {
  if (closed_ || !out_) return;
  flush_buffer();
  out_->commit();
  closed_ = true;
}

}  // namespace blaberus::record
