// The stance controller's computation for all 24 joints in one control tick (issue: under 50 us,
// so it runs in the robot's 1 kHz loop): the centre of mass and the feet by forward kinematics,
// the body from the stance feet, the force distribution, each stance leg's Jacobian, 24 pair
// allocations and 48 pressure loops with their line volumes. Robot V standing on a tripod (the
// other three legs in swing), angles and pressures moving a little every tick.
#include <benchmark/benchmark.h>

#include <cmath>

#include "control/stance_control.h"
#include "dsl/scenario.h"
#include "model/pose.h"
#include "seam/plant_layout.h"

namespace {

using namespace blaberus;

void stance_control_tick(benchmark::State& state) {
  dsl::SourceMap sources;
  const std::string dir = BLABERUS_SOURCE_DIR;
  const auto cfg = dsl::load_robot(dir + "/scenarios/robots/robot5.yaml", {}, &sources);
  const auto model = model::compile_model(cfg, "", &sources);
  const auto pm = pneumatics::compile_pneumatics(*cfg.pneumatics, model, dsl::ForceModelKind::Sarosi, &sources);
  const auto q = model::load_pose(model, dir + "/scenarios/poses/standing.yaml").joint_vector();
  const auto layout = seam::layout_of(model);
  seam::Sensors sensors(layout);
  seam::Commands cmd(layout);
  std::vector<double> duties(4 * q.size());
  control::StanceController c(model, pm, control::StanceControlSettings{}, 1e-3);
  const std::vector<char> tripod{1, 0, 1, 0, 1, 0};
  long k = 0;
  for (auto _ : state) {
    sensors.time.seconds = 1e-3 * static_cast<double>(k);
    const double wobble = 0.01 * std::sin(0.01 * static_cast<double>(k));
    for (std::size_t j = 0; j < q.size(); ++j) {
      auto& js = sensors.joint(static_cast<int>(j));
      js.angle = q[j] + wobble;
      js.flexor_pressure = pm.atmosphere + 200e3 + 1e4 * wobble;
      js.extensor_pressure = pm.atmosphere + 220e3 - 1e4 * wobble;
    }
    c.step(sensors, q, tripod, cmd, duties);
    benchmark::DoNotOptimize(duties.data());
    ++k;
  }
  state.counters["torque_shortfalls"] = static_cast<double>(c.counters().torque_shortfalls);
}
BENCHMARK(stance_control_tick)->Unit(benchmark::kMicrosecond);

}  // namespace
