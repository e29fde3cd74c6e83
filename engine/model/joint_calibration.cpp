#include "model/joint_calibration.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <set>

#include "common/errors.h"
#include "common/text.h"

namespace blaberus::model {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr const char* kHeader = "index,label,joint,b,m,convention,note";
constexpr std::array<const char*, 7> kColumns{"index", "label", "joint", "b", "m", "convention", "note"};

struct Field {
  std::string text;
  int column = 1;  // 1-based, of the field's first character
};

// Splits one CSV line; a double-quoted field may hold commas ("" is a quote inside one).
// Returns false for an unterminated quote.
bool split_fields(const std::string& line, std::vector<Field>& out) {
  out.clear();
  std::size_t i = 0;
  while (true) {
    Field f;
    f.column = static_cast<int>(i) + 1;
    std::size_t lead = i;
    while (lead < line.size() && (line[lead] == ' ' || line[lead] == '\t')) ++lead;
    if (lead < line.size() && line[lead] == '"') {
      std::size_t k = lead + 1;
      bool closed = false;
      while (k < line.size()) {
        if (line[k] == '"') {
          if (k + 1 < line.size() && line[k + 1] == '"') {
            f.text += '"';
            k += 2;
            continue;
          }
          closed = true;
          ++k;
          break;
        }
        f.text += line[k++];
      }
      if (!closed) return false;
      const std::size_t comma = line.find(',', k);
      out.push_back(f);
      if (comma == std::string::npos) return true;
      i = comma + 1;
      continue;
    }
    const std::size_t comma = line.find(',', i);
    f.text = trim(line.substr(i, comma == std::string::npos ? std::string::npos : comma - i));
    out.push_back(f);
    if (comma == std::string::npos) return true;
    i = comma + 1;
  }
}

bool parse_number(const std::string& s, double& v) {
  if (s.empty()) return false;
  const char* b = s.data();
  const char* e = b + s.size();
  if (*b == '+') ++b;
  auto [p, ec] = std::from_chars(b, e, v);
  return ec == std::errc() && p == e && std::isfinite(v);
}

bool parse_int(const std::string& s, int& v) {
  if (s.empty()) return false;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && p == s.data() + s.size();
}

// Where a joint sits in the model: its leg and its index within the leg.
struct JointRef {
  const LegModel* leg = nullptr;
  int j = -1;
};

JointRef find_joint(const Model& model, const std::string& name) {
  const auto dot = name.find('.');
  if (dot == std::string::npos) return {};
  const LegModel* leg = model.find_leg(name.substr(0, dot));
  if (!leg) return {};
  return {leg, leg->joint_index(name.substr(dot + 1))};
}

SourceLoc at_row(const JointCalibrationTable& t, const CalibrationRow& r) { return {t.file.string(), r.line, 0}; }

// count = b + m * deg(q + c): c is the joint's offset from the engine angle in the row's
// convention, in this leg's own signs (convert(q) - convert(0) is q for every convention).
AdcMap map_of(const CalibrationRow& r, const LegModel& leg, int j) {
  const std::vector<double> zero(static_cast<std::size_t>(leg.dof()), 0.0);
  const double c = from_engine(leg, zero, r.convention).at(static_cast<std::size_t>(j));
  return {r.b + r.m * c / kDeg, r.m / kDeg};
}

}  // namespace

JointCalibrationTable load_joint_calibration(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw InputError(SourceLoc{file.string(), 0, 0}, "", "cannot read the joint calibration file", "check the path and its permissions");
  JointCalibrationTable t;
  t.file = file;
  int line_no = 0;
  bool header = false;
  std::vector<Diagnostic> diags;
  auto problem = [&](int col, const std::string& msg, const std::string& hint = {}) {
    diags.push_back({SourceLoc{file.string(), line_no, col}, "", msg, hint});
  };
  std::map<int, int> index_line;
  std::map<std::string, int> joint_line;
  std::string raw;
  std::vector<Field> fields;
  while (std::getline(in, raw)) {
    ++line_no;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    const std::string line = trim(raw);
    if (line.empty() || line.front() == '#') continue;
    if (!header) {
      if (!split_fields(line, fields) || fields.size() != kColumns.size()) {
        problem(1, fmt::format("the header line must be '{}'", kHeader));
        break;
      }
      for (std::size_t c = 0; c < kColumns.size(); ++c)
        if (fields[c].text != kColumns[c])
          problem(fields[c].column, fmt::format("column {} is '{}', expected '{}'", c + 1, fields[c].text, kColumns[c]),
                  fmt::format("the header line is '{}'", kHeader));
      if (!diags.empty()) break;
      header = true;
      continue;
    }
    if (!split_fields(line, fields)) {
      problem(1, "a double quote is not closed");
      continue;
    }
    if (fields.size() != kColumns.size()) {
      problem(1, fmt::format("{} fields, expected {} ({})", fields.size(), kColumns.size(), kHeader),
              "write a note holding a comma in double quotes");
      continue;
    }
    CalibrationRow r;
    r.line = line_no;
    const std::size_t before = diags.size();
    if (!parse_int(fields[0].text, r.index)) problem(fields[0].column, fmt::format("index '{}' is not an integer", fields[0].text));
    r.label = fields[1].text;
    r.joint = fields[2].text;
    if (r.joint.find('.') == std::string::npos)
      problem(fields[2].column, fmt::format("joint '{}' is not leg.joint", r.joint), "e.g. RF.gamma, LM.cf");
    if (!parse_number(fields[3].text, r.b)) problem(fields[3].column, fmt::format("b '{}' is not a number", fields[3].text));
    if (!parse_number(fields[4].text, r.m)) problem(fields[4].column, fmt::format("m '{}' is not a number", fields[4].text));
    else if (r.m == 0.0) problem(fields[4].column, "m is 0: the reading would not depend on the angle");
    bool known = false;
    for (const auto& [v, n] : dsl::EnumNames<AngleConvention>::names)
      if (fields[5].text == n) {
        r.convention = v;
        known = true;
      }
    if (!known)
      problem(fields[5].column, fmt::format("convention '{}' is not one of {}", fields[5].text, dsl::enum_choices<AngleConvention>()));
    r.note = fields[6].text;
    if (diags.size() != before) continue;
    if (auto [it, fresh] = index_line.emplace(r.index, line_no); !fresh)
      problem(fields[0].column, fmt::format("index {} again (line {} has it)", r.index, it->second));
    else if (auto [jt, jfresh] = joint_line.emplace(r.joint, line_no); !jfresh)
      problem(fields[2].column, fmt::format("joint {} again (line {} has it)", r.joint, jt->second));
    else
      t.rows.push_back(std::move(r));
  }
  if (diags.empty() && !header) problem(0, fmt::format("no header line '{}'", kHeader));
  else if (diags.empty() && t.rows.empty()) problem(0, "no calibration rows");
  if (!diags.empty()) throw InputError(std::move(diags));
  return t;
}

std::vector<AdcMap> adc_maps(const JointCalibrationTable& table, const Model& model) {
  std::vector<AdcMap> maps(static_cast<std::size_t>(model.joint_count()));
  std::vector<char> have(maps.size(), 0);
  std::vector<Diagnostic> diags;
  for (const auto& r : table.rows) {
    const JointRef ref = find_joint(model, r.joint);
    if (!ref.leg || ref.j < 0) {
      diags.push_back({at_row(table, r), "", fmt::format("row {} ({}) names joint {}, which robot '{}' lacks", r.index, r.label, r.joint, model.name),
                       "joints are named leg.joint, e.g. RF.gamma"});
      continue;
    }
    const auto k = static_cast<std::size_t>(ref.leg->first_joint + ref.j);
    maps[k] = map_of(r, *ref.leg, ref.j);
    have[k] = 1;
  }
  std::vector<std::string> missing;
  for (const auto& leg : model.legs)
    for (int j = 0; j < leg.dof(); ++j)
      if (!have[static_cast<std::size_t>(leg.first_joint + j)]) missing.push_back(leg.name + "." + leg.joints[static_cast<std::size_t>(j)]);
  if (!missing.empty()) {
    std::string list;
    for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
    diags.push_back({SourceLoc{table.file.string(), 0, 0}, "", fmt::format("no calibration row for joint{} {}", missing.size() > 1 ? "s" : "", list),
                     "every joint of the robot needs one row"});
  }
  if (!diags.empty()) throw InputError(std::move(diags));
  return maps;
}

std::pair<double, double> rom_counts(const AdcMap& map, double rom_min, double rom_max) { return {map.count(rom_min), map.count(rom_max)}; }

void check_rom_fits(const JointCalibrationTable& table, const Model& model, const dsl::RobotConfig& robot, const std::string& rom_set,
                    double tolerance, double full_count, const std::string& rom_key) {
  const auto set = robot.rom.find(rom_set);
  if (set == robot.rom.end()) {
    std::string names;
    for (const auto& [n, s] : robot.rom) names += (names.empty() ? "" : ", ") + n;
    throw InputError(SourceLoc{}, rom_key, fmt::format("robot '{}' has no ROM set '{}' to check the calibration against", model.name, rom_set),
                     "its sets: " + names);
  }
  const std::vector<AdcMap> maps = adc_maps(table, model);
  std::vector<Diagnostic> diags;
  for (const auto& r : table.rows) {
    const JointRef ref = find_joint(model, r.joint);
    const std::string joint_name = ref.leg->joints[static_cast<std::size_t>(ref.j)];
    const auto leg_rom = set->second.find(ref.leg->name);
    const dsl::JointRange* range = nullptr;
    if (leg_rom != set->second.end())
      if (auto jr = leg_rom->second.find(joint_name); jr != leg_rom->second.end()) range = &jr->second;
    if (!range) {
      diags.push_back({at_row(table, r), rom_key, fmt::format("ROM set '{}' has no range for {}", rom_set, r.joint), ""});
      continue;
    }
    const AdcMap& map = maps[static_cast<std::size_t>(ref.leg->first_joint + ref.j)];
    const double lo = (*range)[0].si, hi = (*range)[1].si;
    // The counts a tolerance buys at this joint's resolution.
    const double slack = std::abs(map.gain) * tolerance;
    const auto [c_lo, c_hi] = rom_counts(map, lo, hi);
    const double c_min = std::min(c_lo, c_hi), c_max = std::max(c_lo, c_hi);
    if (c_min >= -slack && c_max <= full_count + slack) continue;
    diags.push_back({at_row(table, r), "",
                     fmt::format("{} (row {}, {}): ROM '{}' {:.2f}..{:.2f} deg reads {:.1f}..{:.1f}, outside the A/D's 0..{:g}{}", r.joint,
                                 r.index, r.label, rom_set, lo / kDeg, hi / kDeg, c_lo, c_hi, full_count,
                                 tolerance > 0 ? fmt::format(" by more than robot.sensors.rom_tolerance ({:g} deg)", tolerance / kDeg) : ""),
                     "check b, m and the row's convention (gamma: appendix on Robot V); a robot built differently from the calibrated one "
                     "needs its own file (or run with dynamics.sensors.enabled=false)"});
  }
  if (!diags.empty()) throw InputError(std::move(diags));
}

}  // namespace blaberus::model
