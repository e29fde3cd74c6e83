// SignalTable: the shared lookups and the CSV reader. The HDF5 reader is signal_table_hdf5.cpp.
#include "record/signal_table.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>

#include "common/errors.h"
#include "common/text.h"
#include "common/errors.h"
#include "record/signal_name.h"

namespace blaberus::record {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Reports problems at a position of one CSV file.
struct CsvSource {
  std::string file;
  [[noreturn]] void fail(int line, std::size_t column, const std::string& message,
                         const std::string& hint = {}) const {
    throw InputError(SourceLoc{file, line, static_cast<int>(column)}, "", message, hint);
  }
};

// Splits a line into cells, remembering each cell's 1-based column for messages.
struct Cell {
  std::string_view text;
  std::size_t column;
};
std::vector<Cell> split_cells(std::string_view line) {
  std::vector<Cell> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::size_t end = comma == std::string_view::npos ? line.size() : comma;
    cells.push_back({line.substr(start, end - start), start + 1});
    if (comma == std::string_view::npos) return cells;
    start = comma + 1;
  }
}

// "name [unit]" -> name, unit.
std::pair<std::string, std::string> parse_header_cell(const CsvSource& src, const Cell& cell) {
  const std::string_view t = cell.text;
  const std::size_t open = t.rfind(" [");
  if (open == std::string_view::npos || t.empty() || t.back() != ']')
    src.fail(1, cell.column, fmt::format("header cell '{}' is not 'name [unit]'", t),
             "for example 'leg.RF.alpha.q [rad]'");
  std::string name(t.substr(0, open));
  std::string unit(t.substr(open + 2, t.size() - open - 3));
  if (auto p = signal_name_problem(name); !p.empty())
    src.fail(1, cell.column, fmt::format("signal name '{}' {}", name, p));
  if (auto p = unit_problem(unit); !p.empty()) src.fail(1, cell.column, fmt::format("unit of '{}' {}", name, p));
  return {std::move(name), std::move(unit)};
}

// from_chars accepts exactly what fmt's "{}" prints, including nan, inf and -inf.
bool parse_number(std::string_view s, double& out) {
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if (first != last && *first == '+') ++first;
  const auto [p, ec] = std::from_chars(first, last, out);
  return ec == std::errc() && p == last;
}

bool is_partial(const std::filesystem::path& p) { return p.extension() == ".partial"; }

}  // namespace

SignalTable::SignalTable(std::filesystem::path source, std::vector<double> time, std::vector<SignalColumn> columns)
    : source_(std::move(source)), time_(std::move(time)), columns_(std::move(columns)) {}

SignalTable SignalTable::read_csv(const std::filesystem::path& file) {
  const CsvSource src{file.string()};
  // Read line by line: a 60 s run logged at 1 kHz is 226 MB of text, and holding it whole beside
  // the parsed columns took the report.html pass to 560 MB.
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(fmt::format("cannot open signal file '{}'", file.string()));
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(file, ec);
  const bool partial = is_partial(file);

  std::size_t header_cells = 0;  // 0: no header yet
  std::vector<SignalColumn> columns;
  std::vector<double> time;
  std::string line;
  int line_no = 0, first_blank = 0;  // a blank line is an error only when a row follows it
  while (std::getline(in, line)) {
    ++line_no;
    if (in.eof() && partial && line_no > 1) break;  // the cut-off last row of an interrupted run
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) {
      if (first_blank == 0) first_blank = line_no;
      continue;
    }
    if (first_blank != 0) {
      if (header_cells == 0) src.fail(1, 1, "the first header cell is '', expected 'time [s]'");
      src.fail(first_blank, 1, "empty line; every row starts with its time");
    }
    if (header_cells == 0) {
      const auto cells = split_cells(line);
      header_cells = cells.size();
      if (cells[0].text != "time [s]")
        src.fail(1, 1, fmt::format("the first header cell is '{}', expected 'time [s]'", cells[0].text));
      std::set<std::string, std::less<>> seen;
      for (std::size_t c = 1; c < cells.size(); ++c) {
        auto [name, unit] = parse_header_cell(src, cells[c]);
        if (!seen.insert(name).second) src.fail(1, cells[c].column, fmt::format("signal '{}' appears twice", name));
        columns.push_back({std::move(name), std::move(unit), {}, {}});
      }
      continue;
    }
    const auto cells = split_cells(line);
    if (time.empty() && bytes > 0) {  // size the columns from the first row's length
      const std::size_t rows = static_cast<std::size_t>(bytes / (line.size() + 1)) + 16;
      time.reserve(rows);
      for (auto& col : columns) {
        col.values.reserve(rows);
        col.present.reserve(rows);
      }
    }
    if (cells.size() != header_cells)
      src.fail(line_no, 1, fmt::format("row has {} cells, the header has {}", cells.size(), header_cells));
    double t = 0.0;
    if (!parse_number(cells[0].text, t) || !std::isfinite(t))
      src.fail(line_no, cells[0].column, fmt::format("time '{}' is not a finite number", cells[0].text));
    if (!time.empty() && !(t > time.back()))
      src.fail(line_no, cells[0].column, fmt::format("time {} does not increase (previous row: {})", t, time.back()));
    time.push_back(t);
    for (std::size_t c = 1; c < cells.size(); ++c) {
      SignalColumn& col = columns[c - 1];
      double v = kNaN;
      const bool present = !cells[c].text.empty();
      if (present && !parse_number(cells[c].text, v))
        src.fail(line_no, cells[c].column, fmt::format("'{}' of signal '{}' is not a number", cells[c].text, col.name));
      col.values.push_back(v);
      col.present.push_back(present);
    }
  }
  if (header_cells == 0) src.fail(0, 0, "the file is empty; expected a header 'time [s],name [unit],...'");
  return SignalTable(file, std::move(time), std::move(columns));
}

SignalTable SignalTable::read(const std::filesystem::path& file_or_run) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(file_or_run, ec)) {
    for (const char* name : {"signals.csv", "signals.h5"})
      if (fs::exists(file_or_run / name, ec)) return read(file_or_run / name);
    std::string hint = "was the run recorded?";
    for (const char* name : {"signals.csv.partial", "signals.h5.partial"})
      if (fs::exists(file_or_run / name, ec))
        hint = fmt::format("the run did not finish; '{}' holds what it wrote", (file_or_run / name).string());
    throw InputError(SourceLoc{file_or_run.string(), 0, 0}, "", "no signals.csv or signals.h5 here", hint);
  }
  const fs::path base = is_partial(file_or_run) ? file_or_run.stem() : file_or_run.filename();
  const auto ext = base.extension();
  if (ext == ".csv") return read_csv(file_or_run);
  if (ext == ".h5" || ext == ".hdf5") return read_hdf5(file_or_run);
  if (!fs::exists(file_or_run, ec)) throw InputError(fmt::format("no such file or run folder '{}'", file_or_run.string()));
  throw InputError(SourceLoc{file_or_run.string(), 0, 0}, "", "not a signal file", "expected .csv or .h5");
}

const SignalColumn* SignalTable::find(std::string_view name) const {
  for (const auto& c : columns_)
    if (c.name == name) return &c;
  return nullptr;
}

const SignalColumn& SignalTable::column(std::string_view name) const {
  if (const auto* c = find(name)) return *c;
  std::vector<std::string> names;
  for (const auto& c : columns_) names.push_back(c.name);
  const std::string near = closest_match(name, names);
  throw InputError(SourceLoc{source_.string(), 0, 0}, std::string(name), "no such signal in this file",
                       near.empty() ? "" : "did you mean '" + near + "'?");
}

std::vector<const SignalColumn*> SignalTable::match(std::string_view pattern) const {
  if (auto p = signal_pattern_problem(pattern); !p.empty())
    throw InputError(fmt::format("signal pattern '{}' {}", pattern, p));
  std::vector<const SignalColumn*> out;
  for (const auto& c : columns_)
    if (glob_match(pattern, c.name)) out.push_back(&c);
  return out;
}

std::vector<const SignalColumn*> SignalTable::select(std::string_view pattern) const {
  auto out = match(pattern);
  if (!out.empty()) return out;
  std::vector<std::string> names;
  for (const auto& c : columns_) names.push_back(c.name);
  auto near = near_patterns(pattern, names);
  for (auto& n : near) n = "'" + n + "'";
  throw InputError(SourceLoc{source_.string(), 0, 0}, std::string(pattern), "no signal matches this pattern",
                   near.empty() ? "'*' matches within one dot part, '**' across parts; 'blaberus signals RUN' lists them"
                                : fmt::format("did you mean {}?", fmt::join(near, " or ")));
}

Series SignalTable::series(const SignalColumn& column) const {
  Series s;
  for (std::size_t r = 0; r < column.values.size() && r < time_.size(); ++r) {
    if (!column.present[r]) continue;
    s.time.push_back(time_[r]);
    s.value.push_back(column.values[r]);
  }
  return s;
}

}  // namespace blaberus::record
