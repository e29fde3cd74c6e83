#pragma once
// A scenario's `render:` block, for any task: the task gives its motion as a render::Timeline
// and gets the snapshot files back for its report.
#include <filesystem>
#include <vector>

#include "analysis/walking_trace.h"
#include "render/robot_pose.h"
#include "tasks/task.h"

namespace blaberus::tasks {

// Checks the render block (views, times within [start, end], mesh files) before the run
// folder exists. Does nothing without a render block.
void validate_snapshots(const dsl::LoadedScenario& loaded, const model::Model& model, double start, double end);

// Renders the block's frames under the run's snapshots/ and records them in the manifest
// ("snapshots": frames, contact sheets, videos, times not drawn). Returns the paths, relative to
// the run folder, to list in the report (contact sheets, or the frames when there is no sheet),
// and a sentence for the report when requested times lie past the end of the motion.
struct SnapshotReport {
  std::vector<std::filesystem::path> shown;
  std::string note;  // "" or "Not drawn: 3 s (the motion ends at 0.183 s)."
};
SnapshotReport write_snapshots(TaskContext& ctx, const render::Timeline& timeline);

// A recorded run's motion from its trace: the joint angles at each logged sample, the feet's
// contact if recorded, and the body where the plant put it (`body_in_world`) or resting on the
// ground for a plant without a world. The timeline refers to `model` and `trace`.
render::Timeline trace_timeline(const model::Model& model, const analysis::WalkingTrace& trace, bool body_in_world);

}  // namespace blaberus::tasks
