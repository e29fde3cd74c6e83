#pragma once
// One line of a hand-written CSV file split at its commas, each cell trimmed and with the column
// where its text starts, so a reader's errors can point at file:line:col.
#include <functional>
#include <istream>
#include <string>
#include <vector>

namespace blaberus {

struct CsvCell {
  std::string text;  // trimmed
  int column;        // 1-based column of the cell's first character
};

std::vector<CsvCell> csv_cells(const std::string& line);

// Calls `row` with the 1-based line number and the cells of every line of `in` that is neither
// blank nor a '#' comment (a trailing '\r' is dropped).
void for_each_csv_line(std::istream& in, const std::function<void(int line, const std::vector<CsvCell>& cells)>& row);

}  // namespace blaberus
