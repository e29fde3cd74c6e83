#include "assemble/air_ramps.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

#include "common/errors.h"

namespace blaberus::assemble {

seam::RunResult run_air_ramp(AirRamps& ramps, const std::string& phase, const AirRampRun& how) {
  const bool up = phase == "up";
  const auto& settings = up ? ramps.up : ramps.down;
  const std::size_t lines = ramps.target.size();
  control::PressureRamp ramp(up ? ramps.target : std::vector<double>(lines, ramps.atmosphere), ramps.atmosphere, settings);
  seam::Plant& plant = how.plant;
  const auto& layout = plant.layout();

  std::ofstream csv;
  if (!how.csv.empty()) {
    const bool fresh = !std::filesystem::exists(how.csv);
    csv.open(how.csv, std::ios::app);
    if (!csv) throw RunError("cannot write " + how.csv.string());
    if (fresh) {
      csv << "phase,t";
      for (std::size_t l = 0; l < lines; ++l) {
        const std::string name = layout.joint_name(static_cast<int>(l / 2)) + (l % 2 ? ".extensor" : ".flexor");
        csv << "," << name << ".demand_kPa," << name << ".p_kPa";
      }
      for (int j = 0; j < layout.joint_count(); ++j) csv << "," << layout.joint_name(j) << ".q_deg";
      csv << "\n";
    }
  }
  // The ramp runs until its slowest line arrives, then a settle of a fifth of that (at least
  // 0.2 s) for the loop to catch up. Its length is known after the first tick, when it has read
  // where every line starts: one tick first, then the rest.
  const seam::Ticks per_tick = plant.clock().ticks("control period", settings.control_dt);
  seam::RunLoop loop(plant, plant.clock().rate_from_ticks("control period", per_tick));
  seam::RunOptions ro;
  ro.stop = how.stop;
  ro.safe_state_at_end = false;
  ro.duration = per_tick;
  std::vector<double> last(lines, std::nan(""));
  std::int64_t before = 0;  // ticks of the earlier part
  const auto observe = [&](const seam::StepView& v) {
    for (std::size_t l = 0; l < lines; ++l) {
      const auto& js = v.sensors.joint(static_cast<int>(l / 2));
      const auto& p = l % 2 ? js.extensor_pressure : js.flexor_pressure;
      last[l] = p ? *p : std::nan("");
    }
    const std::int64_t step = before + v.step;
    if (!csv.is_open() || step % how.decimation != 0) return;
    csv << phase << "," << fmt::format("{:.4f}", static_cast<double>(step) * settings.control_dt);
    for (std::size_t l = 0; l < lines; ++l) csv << fmt::format(",{:.2f},{:.2f}", (ramp.demands()[l] - ramps.atmosphere) / 1e3, (last[l] - ramps.atmosphere) / 1e3);
    for (int j = 0; j < layout.joint_count(); ++j) {
      const auto& q = v.sensors.joint(j).angle;
      csv << fmt::format(",{:.2f}", q ? *q * 180.0 / std::numbers::pi : std::nan(""));
    }
    csv << "\n";
  };
  const auto control = [&ramp](const seam::Sensors& s, seam::Commands& c) { ramp(s, c); };
  if (up && ramps.soft_limits) ramps.soft_limits(false);
  seam::RunResult r = loop.run(ro, control, observe);
  if (r.ok()) {
    before = r.steps;
    const double length = ramp.length() + std::max(0.2, 0.2 * ramp.length());
    ro.duration = std::max<seam::Ticks>(per_tick, static_cast<seam::Ticks>(std::ceil(length / settings.control_dt)) * per_tick - per_tick);
    ro.safe_state_at_end = !up;
    const seam::RunResult rest = loop.run(ro, control, observe);
    const auto start = r.start;
    r = rest;
    r.start = start;
    r.steps += before;
  }
  if (up && ramps.soft_limits) ramps.soft_limits(true);

  // How close every line came: the last reading against the ramp's target.
  double worst = 0;
  std::string worst_line;
  nlohmann::json off = nlohmann::json::array();
  for (std::size_t l = 0; l < lines; ++l) {
    const double e = std::isfinite(last[l]) ? std::abs(last[l] - ramp.target()[l]) : INFINITY;
    const std::string name = layout.joint_name(static_cast<int>(l / 2)) + (l % 2 ? ".extensor" : ".flexor");
    if (e > worst) worst = e, worst_line = name;
    if (e > ramps.tolerance) off.push_back(name);
  }
  double steepest = 0;
  for (std::size_t l = 0; l < lines; ++l) steepest = std::max(steepest, ramp.slope(static_cast<int>(l)));
  ramps.results[phase] = {{"status", std::string(seam::to_string(r.status))},
                          {"seconds", static_cast<double>(r.steps) * settings.control_dt},
                          {"ramp_seconds", ramp.length()},
                          {"largest_demand_step_kPa", ramp.largest_step() / 1e3},
                          {"steepest_slope_kPa_per_s", steepest / 1e3},
                          {"max_rate_kPa_per_s", settings.max_rate / 1e3},
                          {"worst_final_error_kPa", std::isfinite(worst) ? nlohmann::json(worst / 1e3) : nlohmann::json(nullptr)},
                          {"worst_line", worst_line},
                          {"lines_beyond_tolerance", off}};
  if (!off.empty() && r.ok())
    fmt::print(stderr, "warning: after the air ramp {} {} line{} missed the target by more than {:.0f} kPa (worst {} by {:.0f} kPa)\n", phase, off.size(),
               off.size() > 1 ? "s" : "", ramps.tolerance / 1e3, worst_line, worst / 1e3);
  return r;
}

}  // namespace blaberus::assemble
