#pragma once
// What the IK tasks share: grid boxes of foot targets, CSV output and figures of grid solutions.
// The scenario's solvers themselves come from assemble/ik_setup.h.
#include <filesystem>
#include <vector>

#include "assemble/ik_setup.h"
#include "dsl/scenario.h"
#include "ik/grid.h"
#include "tasks/task.h"

namespace blaberus::tasks {

using assemble::check_grid_box;  // assemble/ik_setup.h: the cache's boxes use them too
using assemble::grid_box;

// The seed's grid boxes (section 3.2.2) for middle and rear legs; for the front leg the seed
// repeats the middle box, which misses most of its own validation path (x 0..8 in, swing apex
// z = -4.8 in), so the default front box is x -2..10, y -16..-4, z -12..-3 in.
dsl::GridBoxConfig default_grid_box(const std::string& leg_type);

// ik_grid_<leg>.csv: one row per grid target with status, error and joint angles.
void write_grid_csv(const std::filesystem::path& path, const model::LegModel& leg, const std::vector<ik::GridPoint>& grid);

// Side and top views of a grid: targets solved on target against the rest (like figures 22-24).
std::filesystem::path write_grid_figure(TaskContext& ctx, const model::LegModel& leg, const std::vector<ik::GridPoint>& grid,
                                        const std::string& stem);

}  // namespace blaberus::tasks
