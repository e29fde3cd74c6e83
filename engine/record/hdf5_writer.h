#pragma once
// signals.h5: one extendable, chunked float64 dataset per signal in groups mirroring its dot path
// (/signals/leg/RF/alpha/q) with `unit`, `decimation` and `time` attributes, and one time
// dataset per decimation (/time/decimation_<k>); the full layout is in hdf5_util.h. Values are
// buffered per signal and appended a chunk at a time. Written as "<path>.partial", renamed on
// close(). Meant to run behind a WriterThread.
#include <filesystem>
#include <memory>
#include <vector>

#include "record/row_writer.h"

namespace blaberus::record {

class Hdf5Writer final : public RowWriter {
 public:
  explicit Hdf5Writer(std::filesystem::path path, std::size_t chunk_rows = 1024);
  Hdf5Writer(const Hdf5Writer&) = delete;
  Hdf5Writer& operator=(const Hdf5Writer&) = delete;
  ~Hdf5Writer() override;  // without close(): handles closed, file stays ".partial"

  void open(const std::vector<SignalInfo>& signals) override;
  void write(const RowView& row) override;
  void close() override;

  const std::filesystem::path& path() const { return path_; }

 private:
  struct Impl;
  std::filesystem::path path_;
  std::size_t chunk_rows_;
  std::unique_ptr<Impl> impl_;
  bool closed_ = false;
};

}  // namespace blaberus::record
