// Digitised histories come from other people's scripts: every cell a reader refuses is named
// by line and column, so a bad export is found without a hex editor.
#include "analysis/animal_history_csv.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>

#include "common/csv_cells.h"
#include "common/errors.h"
#include "common/text.h"

namespace blaberus::analysis {
namespace {

// Far more rows than any digitised video has frames; it bounds memory for a file that is not
// what it seems.
constexpr std::size_t kMaxRows = 1'000'000;

bool parse_number(const std::string& s, double& v) {
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, v);
  return r.ec == std::errc{} && r.ptr == end && std::isfinite(v);
}

}  // namespace

AnimalHistory read_animal_history_csv(const std::filesystem::path& file, const std::vector<std::string>& joints) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(SourceLoc{file.string(), 0, 0}, "", "cannot read the animal joint-angle file", "check the path and its permissions");
  AnimalHistory h;
  h.file = file;
  int line_no = 0;
  auto fail = [&](int col, const std::string& msg, const std::string& hint = {}) {
    throw InputError(SourceLoc{file.string(), line_no, col}, "", msg, hint);
  };
  const std::string header_hint = "the first line that is not a comment is the header: t_s, then one <LEG>.<joint> per column (e.g. RF.cf)";
  std::vector<std::string> columns;  // joint per column after t_s
  std::string raw;
  while (std::getline(in, raw)) {
    ++line_no;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    if (raw.find('\0') != std::string::npos) fail(1, "the animal joint-angle file holds NUL bytes: not a CSV text file");
    const std::string line = trim(raw);
    if (line.empty() || line[0] == '#') continue;
    const auto cells = csv_cells(raw);
    if (columns.empty()) {
      if (cells[0].text != "t_s") fail(cells[0].column, fmt::format("the first column is '{}', not the time t_s", cells[0].text), header_hint);
      if (cells.size() < 2) fail(1, "the header names no joint", header_hint);
      for (std::size_t c = 1; c < cells.size(); ++c) {
        const std::string& name = cells[c].text;
        if (std::find(joints.begin(), joints.end(), name) == joints.end()) {
          const std::string near = closest_match(name, joints);
          fail(cells[c].column, fmt::format("column '{}' names no joint of the robot", name),
               near.empty() ? header_hint : "did you mean '" + near + "'?");
        }
        if (h.angles.contains(name)) fail(cells[c].column, fmt::format("joint '{}' has a second column", name), "one column per joint");
        h.angles[name] = {};
        h.column_line[name] = line_no;
        columns.push_back(name);
      }
      continue;
    }
    if (cells.size() != columns.size() + 1)
      fail(cells.back().column, fmt::format("{} cells where the header has {}", cells.size(), columns.size() + 1), "one value per header column");
    if (h.t.size() >= kMaxRows) fail(1, fmt::format("more than {} rows", kMaxRows), "");
    for (std::size_t c = 0; c < cells.size(); ++c) {
      double v = 0;
      if (!parse_number(cells[c].text, v))
        fail(cells[c].column, fmt::format("'{}' is not a finite number", cells[c].text), c == 0 ? "the time in seconds" : "the angle in degrees");
      if (c == 0) {
        if (!h.t.empty() && !(v > h.t.back())) fail(cells[c].column, fmt::format("time {} s does not increase (the row before: {} s)", v, h.t.back()), "");
        h.t.push_back(v);
      } else {
        if (std::abs(v) > 360) fail(cells[c].column, fmt::format("{} deg is more than a turn", v), "the angles are in degrees");
        h.angles[columns[c - 1]].push_back(v);
      }
    }
  }
  if (columns.empty()) throw InputError(SourceLoc{file.string(), line_no > 0 ? 1 : 0, 0}, "", "the animal joint-angle file has no header", header_hint);
  if (h.t.size() < 2) fail(1, fmt::format("{} row{} of angles: a history needs two or more", h.t.size(), h.t.size() == 1 ? "" : "s"), "");
  return h;
}

}  // namespace blaberus::analysis
