#pragma once
// A finished (or interrupted) run's signals read back into memory: the time column and one
// column per signal with its unit, as `blaberus plot` and the tests need them. Reads signals.csv
// and signals.h5 into the same shape; signals sampled with a decimation have absent cells.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace blaberus::record {

struct SignalColumn {
  std::string name;
  std::string unit;
  std::vector<double> values;  // one per row; NaN where the cell is absent
  std::vector<bool> present;   // false where the signal was not sampled (empty CSV cell)
  std::string description{};   // signals.h5 only: what the unit alone does not say
};

// The samples of one signal where it was sampled, for plotting.
struct Series {
  std::vector<double> time;
  std::vector<double> value;
};

class SignalTable {
 public:
  // Malformed input throws InputError naming the file, line and column. A ".partial" file may
  // end in a cut-off line (the writer died); that line is ignored.
  static SignalTable read_csv(const std::filesystem::path& file);
  static SignalTable read_hdf5(const std::filesystem::path& file);
  // A file by its extension (.csv, .h5/.hdf5, optionally + .partial), or a run folder: its
  // signals.csv, else signals.h5.
  static SignalTable read(const std::filesystem::path& file_or_run);

  const std::filesystem::path& source() const { return source_; }
  std::size_t rows() const { return time_.size(); }
  const std::vector<double>& time() const { return time_; }
  const std::vector<SignalColumn>& columns() const { return columns_; }

  const SignalColumn* find(std::string_view name) const;
  // As find(); an unknown name throws InputError naming the file, with a "did you mean" hint.
  const SignalColumn& column(std::string_view name) const;
  // Columns matching a glob ('*' inside a dot part, '**' across parts), in file order.
  // match() may return nothing; select() throws InputError when nothing matches. Both throw
  // InputError for a malformed pattern.
  std::vector<const SignalColumn*> match(std::string_view pattern) const;
  std::vector<const SignalColumn*> select(std::string_view pattern) const;

  Series series(const SignalColumn& column) const;

 private:
  SignalTable(std::filesystem::path source, std::vector<double> time, std::vector<SignalColumn> columns);

  std::filesystem::path source_;
  std::vector<double> time_;
  std::vector<SignalColumn> columns_;
};

}  // namespace blaberus::record
