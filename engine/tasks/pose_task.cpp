// Task `pose`: one pose of the robot, evaluated and drawn. Where every leg's points are
// relative to its BC joint and to the body, which joints lie outside the active ROM, and
// snapshots of the pose (the seed's figure 92 compares Robot III's and Robot V's front feet at
// the same joint angles this way). A study over `robot` puts the robots side by side.
#include <fmt/format.h>

#include <cmath>
#include <sstream>

#include "common/atomic_file.h"
#include "common/errors.h"
#include "kinematics/forward.h"
#include "model/pose.h"
#include "render/robot_pose.h"
#include "tasks/snapshots.h"
#include "tasks/task.h"

namespace blaberus::tasks {
namespace {

constexpr double kIn = 0.0254;
constexpr double kDeg = 180.0 / M_PI;

// The scenario's pose block read as a pose file: its keys lose the "pose." prefix, so errors
// still point at the scenario's lines.
model::Pose scenario_pose(const dsl::LoadedScenario& loaded, const model::Model& model) {
  dsl::SourceMap sources;
  for (const auto& [key, loc] : loaded.sources)
    if (key.rfind("pose.", 0) == 0) sources[key.substr(5)] = loc;
  return model::pose_from_config(model, loaded.scenario.pose, sources, loaded.file.string());
}

}  // namespace

void validate_pose(const dsl::LoadedScenario& loaded, const model::Model& model) {
  scenario_pose(loaded, model);
  validate_snapshots(loaded, model, 0.0, 0.0);
}

bool run_pose(TaskContext& ctx) {
  const auto pose = scenario_pose(ctx.loaded, ctx.model);
  std::ostringstream csv;
  csv << "leg,point,x_bc_in,y_bc_in,z_bc_in,x_body_in,y_body_in,z_body_in\n";
  std::vector<record::Metric> metrics;
  std::vector<std::string> outside;
  for (std::size_t l = 0; l < ctx.model.legs.size(); ++l) {
    const auto& leg = ctx.model.legs[l];
    const auto fk = kinematics::forward_kinematics(leg, pose.q[l]);
    for (int p = 0; p < kinematics::LegPose::kPoints; ++p) {
      const auto& b = fk.bc_frame[static_cast<std::size_t>(p)];
      const auto& w = fk.body_frame[static_cast<std::size_t>(p)];
      csv << fmt::format("{},{},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f}\n", leg.name, kinematics::LegPose::kPointNames[p], b.x() / kIn,
                         b.y() / kIn, b.z() / kIn, w.x() / kIn, w.y() / kIn, w.z() / kIn);
    }
    const auto& foot = fk.bc_frame[4];
    const char* axes[] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a)
      metrics.push_back({fmt::format("{} foot {} from its BC joint", leg.name, axes[a]), foot(a) / kIn, "in", ""});
    int out = 0;
    for (std::size_t j = 0; j < leg.rom.size(); ++j) {
      const double q = pose.q[l][j];
      if (q < leg.rom[j].min - 1e-9 || q > leg.rom[j].max + 1e-9) {
        ++out;
        outside.push_back(fmt::format("{}.{} {:.1f} deg (ROM {:.1f}..{:.1f})", leg.name, leg.joints[j], q * kDeg, leg.rom[j].min * kDeg,
                                      leg.rom[j].max * kDeg));
      }
    }
    metrics.push_back({leg.name + " joints outside the ROM", static_cast<double>(out), "", ""});
  }
  write_file_atomic(ctx.run.file("pose_points.csv"), csv.str());
  ctx.run.write_metrics(metrics);

  render::Timeline tl;
  tl.start = tl.end = 0.0;
  const model::Model* m = &ctx.model;
  tl.pose = [m, pose](double) { return render::from_model_pose(*m, pose); };
  const auto snapshots = write_snapshots(ctx, tl);

  record::Report rep;
  rep.title = "Pose: " + ctx.loaded.scenario.name;
  rep.summary = fmt::format(
      "Robot {}, ROM set '{}' (model {}). Every leg's points (BC joint, coxa I's end, CF, FT, foot) in its BC-joint frame "
      "(body-aligned axes) and in the body frame: pose_points.csv. {}",
      ctx.model.name, ctx.model.rom_set, ctx.model.fingerprint,
      outside.empty() ? std::string("Every joint lies inside the ROM.")
                      : fmt::format("Outside the ROM (forward kinematics does not mind): {}.", fmt::join(outside, "; ")));
  if (!snapshots.note.empty()) rep.summary += " " + snapshots.note;
  rep.metrics = metrics;
  rep.figures = snapshots.shown;
  ctx.run.write_report(rep);
  return true;
}

}  // namespace blaberus::tasks
