#pragma once
// Keeps recorded rows in memory, beside the files (CSV, HDF5), for what a task computes after a
// run (walking metrics, figures): the analysis reads the same values the files hold, from the
// one recording path, instead of a second copy the task fills by hand.
//
//   auto& memory = registry.attach(std::make_unique<MemorySink>(std::vector<std::string>{"joint.**", "body.*"}));
//   registry.freeze(); ... run ... registry.close();
//   const auto* q = memory.find("joint.RF.alpha.q");   // q->t, q->v
//
// It is attached to the registry directly, not behind a writer thread: copying a few hundred
// doubles per logged row is cheaper than handing them to another thread.
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "record/row_writer.h"

namespace blaberus::record {

class MemorySink final : public RowWriter {
 public:
  // Samples of one signal: the times it was sampled at and its values there.
  struct Column {
    const std::vector<double>* t = nullptr;  // shared by every signal of the same decimation
    std::vector<double> v;
    std::size_t size() const { return v.size(); }
  };

  // `keep`: globs of the signals to keep ('*' inside a part, '**' across parts); empty keeps
  // every signal. A malformed glob throws InputError.
  explicit MemorySink(std::vector<std::string> keep = {});

  void open(const std::vector<SignalInfo>& signals) override;
  void write(const RowView& row) override;
  void close() override {}

  // Room for `rows` more rows (after open), so a run of known length does not grow its columns
  // by doubling.
  void reserve(std::size_t rows);

  // The kept column of a signal; nullptr when it was not registered or not kept.
  const Column* find(std::string_view name) const;
  // Moves a kept column's values out, for an analysis that keeps its own copy: the sink then
  // holds no values for it (find() gives an empty column). Empty when not kept.
  std::vector<double> take(std::string_view name);
  std::size_t rows() const { return rows_; }

 private:
  std::vector<std::string> keep_;
  std::map<int, std::vector<double>> times_;  // per decimation
  std::vector<int> decimations_;              // distinct, for the time vectors
  std::vector<std::size_t> kept_;             // signal index of each kept column
  std::vector<int> kept_decimation_;
  std::vector<Column> columns_;
  std::map<std::string, std::size_t, std::less<>> by_name_;  // -> index into columns_
  std::size_t rows_ = 0;
};

}  // namespace blaberus::record
