#include "plant/calibration.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <fstream>

#include "common/csv_cells.h"
#include "common/errors.h"

namespace blaberus::hardware {
namespace {

constexpr double kPsi = 6894.757293168;  // Pa per psi
constexpr double kTableFull = 255;       // the seed's A/D: 8 bits

bool parse_number(const std::string& s, double& out) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(out);
}

}  // namespace

PressureCalibration load_pressure_calibration(const std::filesystem::path& file, const seam::PlantLayout& layout) {
  const std::string f = file.string();
  std::ifstream in(file);
  if (!in) throw InputError(SourceLoc{f}, "", "cannot read the pressure calibration", "hardware.pressure_calibration names a CSV file");
  PressureCalibration cal;
  cal.file = file;
  cal.lines.assign(static_cast<std::size_t>(2 * layout.joint_count()), {});
  std::vector<int> seen(cal.lines.size(), 0);
  bool header = false;
  for_each_csv_line(in, [&](int line, const std::vector<CsvCell>& cells) {
    if (!header) {
      if (cells.size() != 3 || cells[0].text != "line" || cells[1].text != "m" || cells[2].text != "b")
        throw InputError(SourceLoc{f, line, 1}, "", "the header is not 'line,m,b'", "the first line that is not a comment is 'line,m,b'");
      header = true;
      return;
    }
    if (cells.size() != 3) throw InputError(SourceLoc{f, line, 1}, "", fmt::format("{} fields, expected 3 (line,m,b)", cells.size()));
    const std::string& name = cells[0].text;
    const auto dot = name.rfind('.');
    const std::string muscle = dot == std::string::npos ? "" : name.substr(dot + 1);
    const int joint = dot == std::string::npos ? -1 : layout.find_joint(name.substr(0, dot));
    if (joint < 0 || (muscle != "flexor" && muscle != "extensor"))
      throw InputError(SourceLoc{f, line, cells[0].column}, "line", fmt::format("'{}' is not a pressure line of this robot", name),
                       fmt::format("lines are written joint.flexor or joint.extensor, e.g. {}.flexor", layout.joint_name(0)));
    const std::size_t k = static_cast<std::size_t>(2 * joint + (muscle == "extensor" ? 1 : 0));
    if (seen[k] != 0) throw InputError(SourceLoc{f, line, cells[0].column}, "line", fmt::format("{} already has a row on line {}", name, seen[k]));
    LineCalibration c;
    if (!parse_number(cells[1].text, c.m) || c.m <= 0)
      throw InputError(SourceLoc{f, line, cells[1].column}, "m", fmt::format("'{}' is not a positive number of psi per count", cells[1].text));
    if (!parse_number(cells[2].text, c.b))
      throw InputError(SourceLoc{f, line, cells[2].column}, "b", fmt::format("'{}' is not a number of psi", cells[2].text));
    c.line = line;
    seen[k] = line;
    cal.lines[k] = c;
  });
  for (std::size_t k = 0; k < seen.size(); ++k)
    if (seen[k] == 0)
      throw InputError(SourceLoc{f}, "", fmt::format("the line {}.{} has no row", layout.joint_name(static_cast<int>(k / 2)), k % 2 ? "extensor" : "flexor"),
                       "every joint needs a flexor and an extensor row");
  return cal;
}

ChannelCalibration::ChannelCalibration(std::vector<model::AdcMap> angle_a, PressureCalibration pressure, int bits, double atmosphere)
    : angle_a_(std::move(angle_a)), pressure_(std::move(pressure)), bits_(bits), full_(std::ldexp(1.0, bits) - 1), atmosphere_(atmosphere) {
  if (pressure_.lines.size() != 2 * angle_a_.size())
    throw InputError(SourceLoc{pressure_.file.string()}, "", fmt::format("{} pressure lines for {} joints", pressure_.lines.size(), angle_a_.size()));
}

double ChannelCalibration::angle(int joint, int side, double count) const {
  return angle_map(joint).angle(side == 0 ? count : full_ - count);
}

double ChannelCalibration::angle_count(int joint, int side, double q) const {
  const double a = angle_map(joint).count(q);
  return side == 0 ? a : full_ - a;
}

double ChannelCalibration::pressure(int line, double count) const {
  const auto& c = pressure_.lines.at(static_cast<std::size_t>(line));
  return (c.m * count * kTableFull / full_ + c.b) * kPsi + atmosphere_;
}

double ChannelCalibration::pressure_count(int line, double absolute) const {
  const auto& c = pressure_.lines.at(static_cast<std::size_t>(line));
  return ((absolute - atmosphere_) / kPsi - c.b) / c.m * full_ / kTableFull;
}

double ChannelCalibration::pressure_resolution(int line) const {
  return pressure_.lines.at(static_cast<std::size_t>(line)).m * kTableFull / full_ * kPsi;
}

}  // namespace blaberus::hardware
