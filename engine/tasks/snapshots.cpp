#include "tasks/snapshots.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "mesh/robot_meshes.h"
#include "render/snapshots.h"

namespace blaberus::tasks {

void validate_snapshots(const dsl::LoadedScenario& loaded, const model::Model& model, double start, double end) {
  const auto& r = loaded.scenario.render;
  if (!r) return;
  render::validate_render(*r, start, end, loaded.sources, "render", loaded.file.string());
  (void)mesh::load_robot_meshes(loaded.scenario.robot, model, &loaded.sources, "robot.");
}

SnapshotReport write_snapshots(TaskContext& ctx, const render::Timeline& timeline) {
  const auto& r = ctx.loaded.scenario.render;
  if (!r) return {};
  const auto meshes = mesh::load_robot_meshes(ctx.loaded.scenario.robot, ctx.model, &ctx.loaded.sources, "robot.");
  ctx.progress.update("render snapshots", 0, 1);
  const auto files = render::render_timeline(ctx.model, meshes, timeline, *r, ctx.run.snapshots_dir());
  ctx.progress.finish();
  auto rel = [&](const std::filesystem::path& p) { return std::filesystem::relative(p, ctx.run.dir()); };
  nlohmann::ordered_json j;
  auto list = [&](const std::vector<std::filesystem::path>& ps) {
    auto a = nlohmann::ordered_json::array();
    for (const auto& p : ps) a.push_back(rel(p).generic_string());
    return a;
  };
  j["frames"] = list(files.frames);
  j["contact_sheets"] = list(files.contact_sheets);
  j["videos"] = list(files.videos);
  if (!files.video_note.empty()) j["video_note"] = files.video_note;
  if (!files.not_drawn.empty()) j["not_drawn_after_end_s"] = files.not_drawn;
  ctx.run.set_field("snapshots", j);
  SnapshotReport out;
  for (const auto& p : files.contact_sheets.empty() ? files.frames : files.contact_sheets) out.shown.push_back(rel(p));
  if (!files.not_drawn.empty())
    out.note = fmt::format("Snapshots not drawn at {} s: the motion ends at {:.3f} s.", fmt::join(files.not_drawn, ", "), timeline.end);
  return out;
}

render::Timeline trace_timeline(const model::Model& model, const analysis::WalkingTrace& tr, bool body_in_world) {
  render::Timeline tl;
  tl.start = 0;
  tl.end = tr.t.empty() ? 0.0 : tr.t.back();
  tl.pose = [&model, &tr, body_in_world](double t) {
    render::RobotPose p;
    std::size_t k = 0;
    while (k + 1 < tr.t.size() && tr.t[k + 1] <= t) ++k;
    for (const auto& leg : model.legs) {
      std::vector<double> q;
      for (int j = 0; j < leg.dof(); ++j) {
        const auto& col = tr.q[static_cast<std::size_t>(leg.first_joint + j)];
        q.push_back(col.empty() ? 0.0 : col[k]);
      }
      p.q.push_back(q);
      p.contact.push_back(tr.foot_contact.empty() ? 0 : tr.foot_contact[static_cast<std::size_t>(leg.index)][k]);
    }
    p.rest_on_ground = !body_in_world;
    if (body_in_world && k < tr.body_pos.size()) {
      p.body.linear() = analysis::body_rotation(tr.body_rpy[k]);
      p.body.translation() = tr.body_pos[k];
    }
    return p;
  };
  return tl;
}

}  // namespace blaberus::tasks
