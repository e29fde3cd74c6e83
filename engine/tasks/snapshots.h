#pragma once
// A scenario's `render:` block, for any task: the task gives its motion as a render::Timeline
// and gets the snapshot files back for its report.
#include <filesystem>
#include <vector>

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

}  // namespace blaberus::tasks
