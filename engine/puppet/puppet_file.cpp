// A puppet file is what moves the robot: the reader refuses anything it is not sure of, and
// names the line and column, so a hand-edited or truncated file is found before a valve opens.
#include "puppet/puppet_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>

#include "common/atomic_file.h"
#include "common/csv_cells.h"
#include "common/errors.h"
#include "common/text.h"

namespace blaberus::puppet {
namespace {

// Hours of a run at the control rate; it bounds memory for a file that is not what it seems.
constexpr std::size_t kMaxRows = 2'000'000;
constexpr double kMaxRate = 100e3;          // [Hz], the scenario language's largest control rate
constexpr double kTimeTolerance = 0.01;     // of a period
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr const char* kHeaderHint = "the first line that is not a comment is the header: t, then every joint as <LEG>.<joint> (e.g. RF.gamma)";

bool parse_number(const std::string& s, double& v) {
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, v);
  return r.ec == std::errc{} && r.ptr == end && std::isfinite(v);
}

// "# key: value" -> key, value and the value's column; false for a plain comment.
bool header_field(const std::string& raw, std::string& key, std::string& value, int& value_column) {
  const auto hash = raw.find('#');
  const auto colon = raw.find(':', hash);
  if (colon == std::string::npos) return false;
  key = trim(std::string_view(raw).substr(hash + 1, colon - hash - 1));
  if (key.empty() || key.find(' ') != std::string::npos) return false;
  value = trim(std::string_view(raw).substr(colon + 1));
  const auto v = raw.find_first_not_of(" \t", colon + 1);
  value_column = static_cast<int>(v == std::string::npos ? colon + 1 : v) + 1;
  return true;
}

}  // namespace

std::vector<std::string> joint_names(const model::Model& model) {
  std::vector<std::string> names;
  for (const auto& leg : model.legs)
    for (const auto& j : leg.joints) names.push_back(leg.name + "." + j);
  return names;
}

std::vector<std::string> leg_names(const model::Model& model) {
  std::vector<std::string> names;
  for (const auto& leg : model.legs) names.push_back(leg.name);
  return names;
}

PuppetFile empty_puppet(const model::Model& model, double rate, bool with_stance) {
  PuppetFile p;
  p.rate = rate;
  p.robot = model.name;
  p.joints = joint_names(model);
  p.legs = leg_names(model);
  p.has_stance.assign(p.legs.size(), with_stance);
  return p;
}

PuppetFile load_puppet(const std::filesystem::path& file, const model::Model& model) {
  const std::string f = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(SourceLoc{f, 0, 0}, "", "cannot read the puppet file", "check the path and its permissions");
  PuppetFile p;
  p.file = file;
  p.joints = joint_names(model);
  p.legs = leg_names(model);
  p.has_stance.assign(p.legs.size(), false);
  const std::size_t nj = p.joints.size(), nl = p.legs.size();
  std::map<std::string, std::size_t> joint_index, leg_index;
  for (std::size_t j = 0; j < nj; ++j) joint_index[p.joints[j]] = j;
  for (std::size_t l = 0; l < nl; ++l) leg_index[p.legs[l]] = l;

  int line_no = 0;
  auto fail = [&](int col, const std::string& msg, const std::string& hint = {}) { throw InputError(SourceLoc{f, line_no, col}, "", msg, hint); };
  bool header_row = false, angles = false;
  int rate_line = 0;
  // Per cell of a row after t: the joint it holds, or (as nj + leg) the leg whose stance it is.
  std::vector<std::size_t> slot;
  std::vector<char> stance_row(nl, 1);
  std::string raw;
  while (std::getline(in, raw)) {
    ++line_no;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    if (raw.find('\0') != std::string::npos) fail(1, "the puppet file holds NUL bytes: not a CSV text file");
    const std::string text = trim(raw);
    if (line_no == 1) {
      const std::string magic = text.starts_with('#') ? trim(std::string_view(text).substr(1)) : std::string();
      if (magic.starts_with("blaberus puppet ") && magic != kMagic)
        fail(1, fmt::format("'{}': a version this engine does not read", magic), fmt::format("the first line is '# {}'", kMagic));
      if (magic != kMagic) fail(1, "not a puppet file: the first line is not '# " + std::string(kMagic) + "'", "blaberus puppet record | plan write one");
      continue;
    }
    if (text.empty()) continue;
    if (text[0] == '#') {
      std::string key, value;
      int col = 1;
      if (header_row || !header_field(raw, key, value, col)) continue;  // a comment
      if (key == "rate") {
        if (rate_line) fail(1, fmt::format("a second rate line (the first is line {})", rate_line), "one '# rate: <Hz>' line");
        std::string number = value;
        if (number.ends_with("Hz")) number = trim(number.substr(0, number.size() - 2));
        if (!parse_number(number, p.rate) || !(p.rate > 0) || p.rate > kMaxRate)
          fail(col, fmt::format("rate '{}' is not a number of rows per second in (0, {:g}] Hz", value, kMaxRate), "e.g. '# rate: 100'");
        rate_line = line_no;
      } else if (key == "angles") {
        if (value != kAngles)
          fail(col, fmt::format("angles '{}': this engine reads '{}' only", value, kAngles), "write the joint angles in degrees, in the engine's convention (README \"Conventions\")");
        angles = true;
      } else if (key == "robot") {
        p.robot = value;
      } else if (key == "source") {
        p.source = value;
      }
      continue;
    }
    const auto cells = csv_cells(raw);
    if (!header_row) {
      if (!rate_line) fail(1, "no '# rate: <Hz>' line before the header row", "the rows' rate, e.g. '# rate: 100'");
      if (!angles) fail(1, fmt::format("no '# angles: {}' line before the header row", kAngles), "the unit and convention of the angles");
      if (cells[0].text != "t") fail(cells[0].column, fmt::format("the first column is '{}', not the time t", cells[0].text), kHeaderHint);
      std::vector<int> seen(nj + nl, 0);  // the column that named each joint or stance
      std::vector<std::string> names = p.joints;
      for (const auto& l : p.legs) names.push_back("stance." + l);
      for (std::size_t c = 1; c < cells.size(); ++c) {
        const std::string& name = cells[c].text;
        std::size_t s = 0;
        if (auto it = joint_index.find(name); it != joint_index.end()) {
          s = it->second;
        } else if (auto lt = name.starts_with("stance.") ? leg_index.find(name.substr(7)) : leg_index.end(); lt != leg_index.end()) {
          s = nj + lt->second;
        } else {
          const std::string near = closest_match(name, names);
          fail(cells[c].column, fmt::format("column '{}' is no joint of {} and no stance.<LEG>", name, model.name),
               near.empty() ? kHeaderHint : "did you mean '" + near + "'?");
        }
        if (seen[s]) fail(cells[c].column, fmt::format("'{}' has a second column (the first is at column {})", name, seen[s]), "one column each");
        seen[s] = cells[c].column;
        slot.push_back(s);
      }
      std::string missing;
      std::size_t n_missing = 0;
      for (std::size_t j = 0; j < nj; ++j)
        if (!seen[j] && ++n_missing <= 4) missing += (missing.empty() ? "" : ", ") + p.joints[j];
      if (n_missing)
        fail(static_cast<int>(raw.size()) + 1, fmt::format("{} joint{} of {} without a column: {}{}", n_missing, n_missing == 1 ? "" : "s", model.name, missing, n_missing > 4 ? ", ..." : ""),
             "a puppet file holds a target for every joint");
      for (std::size_t l = 0; l < nl; ++l) p.has_stance[l] = seen[nj + l] != 0;
      header_row = true;
      continue;
    }
    if (cells.size() != slot.size() + 1)
      fail(cells.back().column, fmt::format("{} cells where the header has {}", cells.size(), slot.size() + 1), "one value per header column");
    const std::size_t r = p.rows();
    if (r >= kMaxRows) fail(1, fmt::format("more than {} rows", kMaxRows), "");
    double t = 0;
    if (!parse_number(cells[0].text, t)) fail(cells[0].column, fmt::format("time '{}' is not a finite number", cells[0].text), "the time in seconds");
    const double want = static_cast<double>(r) / p.rate;
    if (std::abs(t - want) > kTimeTolerance / p.rate)
      fail(cells[0].column, fmt::format("t = {} s, but row {} at {:g} Hz is at t = {:.6f} s", cells[0].text, r + 1, p.rate, want),
           fmt::format("one row per 1/rate from t = 0; the rate is on line {}", rate_line));
    p.q.resize(p.q.size() + nj);
    p.columns.resize(p.q.size());
    std::fill(stance_row.begin(), stance_row.end(), 1);
    for (std::size_t c = 1; c < cells.size(); ++c) {
      const auto& cell = cells[c];
      const std::size_t s = slot[c - 1];
      if (s >= nj) {
        if (cell.text != "0" && cell.text != "1")
          fail(cell.column, fmt::format("stance.{} is '{}', not 0 or 1", p.legs[s - nj], cell.text), "1 stance, 0 swing");
        stance_row[s - nj] = cell.text == "1" ? 1 : 0;
        continue;
      }
      double v = 0;
      if (!parse_number(cell.text, v)) fail(cell.column, fmt::format("{} is '{}', not a finite number", p.joints[s], cell.text), "the angle in degrees");
      if (std::abs(v) > 360) fail(cell.column, fmt::format("{} is {} deg: more than a turn", p.joints[s], cell.text), "the angles are in degrees");
      p.q[r * nj + s] = v * kDeg;
      p.columns[r * nj + s] = cell.column;
    }
    p.stance.insert(p.stance.end(), stance_row.begin(), stance_row.end());
    p.lines.push_back(line_no);
  }
  if (line_no == 0) fail(1, "the puppet file is empty", std::string("its first line is '# ") + kMagic + "'");
  if (!header_row) fail(1, "the puppet file has no header row", kHeaderHint);
  if (p.rows() < 2)
    fail(1, fmt::format("{} row{}: a puppet file has at least two", p.rows(), p.rows() == 1 ? "" : "s"), "one row per 1/rate from t = 0");
  return p;
}

std::string format_puppet(const PuppetFile& p) {
  std::string s = fmt::format("# {}\n# rate: {}\n", kMagic, p.rate);
  if (!p.robot.empty()) s += "# robot: " + p.robot + "\n";
  if (!p.source.empty()) s += "# source: " + p.source + "\n";
  s += fmt::format("# angles: {}\n", kAngles);
  s += "t";
  for (const auto& j : p.joints) s += "," + j;
  for (std::size_t l = 0; l < p.legs.size(); ++l)
    if (p.has_stance[l]) s += ",stance." + p.legs[l];
  s += "\n";
  const std::size_t nl = p.legs.size();
  // Microseconds (finer above 10 kHz, so a time stays well inside the reader's 1 % of a period)
  // and ten-thousandths of a degree: far finer than the robot's 8-bit sensors.
  const int digits = std::max(6, static_cast<int>(std::ceil(std::log10(p.rate))) + 3);
  for (std::size_t r = 0; r < p.rows(); ++r) {
    s += fmt::format("{:.{}f}", p.time(r), digits);
    for (double q : p.row(r)) s += fmt::format(",{:.4f}", q / kDeg);
    for (std::size_t l = 0; l < nl; ++l)
      if (p.has_stance[l]) s += p.stance[r * nl + l] ? ",1" : ",0";
    s += "\n";
  }
  return s;
}

void write_puppet(const std::filesystem::path& file, const PuppetFile& p) {
  if (!file.parent_path().empty()) std::filesystem::create_directories(file.parent_path());
  write_file_atomic(file, format_puppet(p));
}

}  // namespace blaberus::puppet
