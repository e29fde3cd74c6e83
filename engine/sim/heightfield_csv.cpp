// The heightfield file format of sim/terrain.h. Every problem names the line and column, since
// such files are typically exported from a scan or a script and a bad cell is hard to find.
#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <string>

#include "common/csv_cells.h"
#include "common/text.h"
#include "dsl/units.h"
#include "sim/terrain.h"

namespace blaberus::sim {
namespace {

// Large enough for a 4 m square at 1 mm; it bounds memory for a file that is not what it seems.
constexpr int kMaxSide = 4096;
// Far beyond any terrain a robot walks, and small enough that Bullet's bounding boxes stay sane.
constexpr double kMaxHeight = 1000.0;  // [m]

}  // namespace

Terrain::Grid read_heightfield_csv(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(SourceLoc{file.string(), 0, 0}, "", "cannot read the heightfield file", "check the path and its permissions");
  int line_no = 0;
  auto fail = [&](int col, const std::string& msg, const std::string& hint = {}) {
    throw InputError(SourceLoc{file.string(), line_no, col}, "", msg, hint);
  };
  const std::string unit_hint = "the first line names the unit of the heights, e.g. '# unit: in' or '# unit: mm'";
  double scale = 0;  // SI per file unit; 0 until the unit line
  Terrain::Grid g;
  int first_row_line = 0;
  bool any_text = false;
  std::string raw;
  while (std::getline(in, raw)) {
    ++line_no;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    if (raw.find('\0') != std::string::npos) fail(1, "the heightfield file holds NUL bytes: not a CSV text file");
    const std::string line = trim(raw);
    if (line.empty()) continue;
    any_text = true;
    if (line[0] == '#') {
      const std::string body = trim(line.substr(1));
      if (body.rfind("unit:", 0) != 0) continue;  // a comment
      const std::string unit = trim(body.substr(5));
      if (scale != 0) fail(1, "the unit is given twice");
      if (g.ny > 0) fail(1, "the unit line must come before the heights", unit_hint);
      const auto u = dsl::parse_unit(unit);
      if (!u) fail(1, fmt::format("unknown unit '{}'", unit), "length units: " + dsl::units_for(dsl::dims::Length));
      if (u->dim != dsl::dims::Length)
        fail(1, fmt::format("'{}' is a unit of {}; heights need a length unit", unit, dsl::dim_name(u->dim)),
             "length units: " + dsl::units_for(dsl::dims::Length));
      scale = u->scale;
      continue;
    }
    if (scale == 0) fail(1, "no unit line before the heights", unit_hint);
    const auto cells = csv_cells(raw);
    if (g.ny == 0) {
      g.nx = static_cast<int>(cells.size());
      first_row_line = line_no;
      if (g.nx > kMaxSide) fail(1, fmt::format("a row of {} heights is more than the {} this reader takes", g.nx, kMaxSide));
    } else if (static_cast<int>(cells.size()) != g.nx) {
      const int col = static_cast<int>(cells.size()) > g.nx ? cells[static_cast<std::size_t>(g.nx)].column
                                                            : static_cast<int>(raw.size()) + 1;
      fail(col, fmt::format("this row has {} heights, the first row (line {}) has {}", cells.size(), first_row_line, g.nx),
           "every row must have one height per x column");
    }
    if (g.ny >= kMaxSide) fail(1, fmt::format("more than {} rows of heights", kMaxSide));
    for (const auto& c : cells) {
      if (c.text.empty()) fail(c.column, "an empty value where a height belongs");
      double v = 0;
      const char* b = c.text.data();
      const char* e = b + c.text.size();
      if (e - b > 1 && *b == '+') ++b;  // from_chars takes no '+', spreadsheets write one
      auto [p, ec] = std::from_chars(b, e, v);
      if (ec == std::errc::result_out_of_range) fail(c.column, fmt::format("'{}' is out of range", c.text));
      if (ec != std::errc{} || p != e) fail(c.column, fmt::format("'{}' is not a number", c.text));
      if (!std::isfinite(v)) fail(c.column, fmt::format("'{}' is not a finite height", c.text));
      if (std::abs(v * scale) > kMaxHeight)
        fail(c.column, fmt::format("height '{}' is more than {:g} m from zero", c.text, kMaxHeight), "check the unit line");
      g.z.push_back(v * scale);
    }
    ++g.ny;
  }
  if (in.bad()) throw InputError(SourceLoc{file.string(), line_no, 0}, "", "reading the heightfield file failed");
  if (line_no == 0 || !any_text) throw InputError(SourceLoc{file.string(), 1, 0}, "", "the heightfield file is empty", unit_hint);
  if (g.ny == 0) throw InputError(SourceLoc{file.string(), line_no, 0}, "", "the heightfield file holds no rows of heights");
  if (g.nx < 2 || g.ny < 2)
    throw InputError(SourceLoc{file.string(), first_row_line, 0}, "",
                     fmt::format("a heightfield needs at least 2 rows and 2 columns of heights, got {} x {}", g.ny, g.nx));
  return g;
}

}  // namespace blaberus::sim
