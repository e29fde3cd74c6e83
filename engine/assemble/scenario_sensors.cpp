#include "assemble/scenario_sensors.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace blaberus::assemble {
namespace {

constexpr double kTableFullCount = 255;  // table 11's counts are the A/D board's 8 bits (seed 8.1)
constexpr double kDeg = std::numbers::pi / 180;

// The map with its offset shifted just enough that [lo, hi] reads inside 0..full (centred when the
// span is narrower than the range); the gain is kept. Returns the shift [counts].
double rezero(model::AdcMap& m, double lo, double hi, double full) {
  const double a = m.count(lo), b = m.count(hi);
  const double c_lo = std::min(a, b), c_hi = std::max(a, b);
  double shift = 0;
  if (c_hi - c_lo > full) shift = 0.5 * full - 0.5 * (c_lo + c_hi);
  else if (c_lo < 0) shift = -c_lo;
  else if (c_hi > full) shift = full - c_hi;
  m.offset += shift;
  return shift;
}

}  // namespace

std::optional<model::JointCalibrationTable> robot_calibration(const dsl::LoadedScenario& loaded, const model::Model& model) {
  const auto& robot = loaded.scenario.robot;
  if (!robot.sensors || robot.sensors->calibration.empty()) return std::nullopt;
  const auto& cfg = *robot.sensors;
  auto table = model::load_joint_calibration(dsl::path_from_key(loaded, "robot.sensors.calibration", cfg.calibration));
  const std::string rom_set = cfg.check_rom.empty() ? robot.default_rom : cfg.check_rom;
  try {
    model::check_rom_fits(table, model, robot, rom_set, cfg.rom_tolerance.si, kTableFullCount);
  } catch (const InputError& e) {
    // A ROM set the robot lacks is the key's fault: say where it was written.
    const auto& d = e.diagnostics();
    if (d.size() == 1 && d.front().loc.file.empty()) throw InputError(dsl::source_of(loaded, "robot.sensors.check_rom"), d.front().key_path, d.front().message, d.front().hint);
    throw;
  }
  return table;
}

std::vector<std::string> joints_beyond_sensor_span(const sim::SensorModel& sensors, const model::Model& model) {
  std::vector<std::string> out;
  for (const auto& leg : model.legs)
    for (int j = 0; j < leg.dof(); ++j) {
      const int k = leg.first_joint + j;
      const auto [lo, hi] = sensors.calibrated_range(k);
      const auto& rom = leg.rom[static_cast<std::size_t>(j)];
      // Half a count of slack: the span's ends are read exactly.
      const double half = 0.5 * sensors.angle_resolution(k);
      if (rom.min >= lo - half && rom.max <= hi + half) continue;
      out.push_back(fmt::format("{}.{} (ROM {:.1f}..{:.1f} deg, reads {:.1f}..{:.1f} deg)", leg.name, leg.joints[static_cast<std::size_t>(j)],
                                rom.min / kDeg, rom.max / kDeg, lo / kDeg, hi / kDeg));
    }
  return out;
}

std::vector<model::AdcMap> scenario_angle_maps(const dsl::LoadedScenario& loaded, const model::Model& model, int bits, bool announce,
                                               double generic_margin) {
  const auto& s = loaded.scenario;
  const auto table = robot_calibration(loaded, model);
  if (!table) {
    std::vector<std::pair<double, double>> ranges;
    for (const auto& leg : model.legs)
      for (const auto& rom : leg.rom) ranges.emplace_back(rom.min, rom.max);
    return sim::SensorModel::span_maps(ranges, generic_margin, bits);
  }
  std::vector<model::AdcMap> maps = model::adc_maps(*table, model);
  for (auto& m : maps) m = sim::SensorModel::rescaled(m, kTableFullCount, bits);
  std::string shifted;
  const double full = std::ldexp(1.0, bits) - 1;  // the highest count
  if (s.robot.sensors->rezero)
    for (const auto& leg : model.legs)
      for (int j = 0; j < leg.dof(); ++j) {
        const auto& rom = leg.rom[static_cast<std::size_t>(j)];
        auto& m = maps[static_cast<std::size_t>(leg.first_joint + j)];
        if (const double shift = rezero(m, rom.min, rom.max, full); shift != 0)
          shifted += fmt::format("{}{}.{} by {:+.1f} counts", shifted.empty() ? "" : ", ", leg.name, leg.joints[static_cast<std::size_t>(j)],
                                 shift * kTableFullCount / full);
      }
  if (announce && !shifted.empty())
    fmt::print(stderr, "note: the joint sensors ({}) are re-zeroed to ROM '{}' (robot.sensors.rezero; the gains m are table 11's): {}\n",
               table->file.filename().string(), model.rom_set, shifted);
  return maps;
}

std::unique_ptr<sim::SensorModel> scenario_sensor_model(const dsl::LoadedScenario& loaded, const model::Model& model,
                                                        const pneumatics::PneumaticModel* pm, bool announce) {
  const auto& s = loaded.scenario;
  if (!dsl::sensors_enabled(s)) return nullptr;
  dsl::SensorModelConfig cfg = s.dynamics.sensors;
  cfg.enabled = true;
  // Without pneumatics no pressure is read; the full scale then only has to be valid.
  const double full_scale = pm ? pm->supply.regulator_absolute * 1.25 : 1e6;
  auto sm = std::make_unique<sim::SensorModel>(cfg, scenario_angle_maps(loaded, model, cfg.bits, announce, cfg.calibration_margin.si), full_scale, s.seed);
  // Only a calibration file can leave part of the ROM unread (the generic span covers it).
  const bool calibrated = s.robot.sensors && !s.robot.sensors->calibration.empty();
  if (announce && calibrated)
    if (const auto beyond = joints_beyond_sensor_span(*sm, model); !beyond.empty()) {
      std::string list;
      for (const auto& b : beyond) list += (list.empty() ? "" : ", ") + b;
      fmt::print(stderr, "warning: the joint sensors ({}) do not read all of ROM '{}' on {} joint{}; beyond their span the controller "
                         "sees the saturated end: {}\n",
                 std::filesystem::path(s.robot.sensors->calibration).filename().string(), model.rom_set, beyond.size(), beyond.size() > 1 ? "s" : "", list);
    }
  return sm;
}

}  // namespace blaberus::assemble
