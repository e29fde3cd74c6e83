#pragma once
// One line of a hand-written CSV file split at its commas, each cell trimmed and with the column
// where its text starts, so a reader's errors can point at file:line:col.
#include <string>
#include <vector>

namespace blaberus {

struct CsvCell {
  std::string text;  // trimmed
  int column;        // 1-based column of the cell's first character
};

std::vector<CsvCell> csv_cells(const std::string& line);

}  // namespace blaberus
