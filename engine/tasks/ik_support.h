#pragma once
// What the IK tasks share: scenario settings turned into solver options, grid boxes, weights
// files found relative to the file that names them, CSV output of grid solutions.
#include <filesystem>
#include <vector>

#include "dsl/scenario.h"
#include "ik/grid.h"
#include "ik/leg_solver.h"
#include "tasks/task.h"

namespace blaberus::tasks {

// A path written under `key`, relative to the directory of the file it was written in.
std::filesystem::path path_from(const dsl::LoadedScenario& loaded, const std::string& key, const std::string& value);

ik::MmpOptions mmp_options(const dsl::MmpConfig& cfg, const model::LegModel& leg);
ik::GridBox grid_box(const dsl::GridBoxConfig& cfg);
// A box's problems (a range written [max, min], too many points) at the key that is wrong.
void check_grid_box(const dsl::LoadedScenario& loaded, const dsl::GridBoxConfig& cfg, const std::string& key,
                    std::vector<Diagnostic>& diags);

// The seed's grid boxes (section 3.2.2) for middle and rear legs; for the front leg the seed
// repeats the middle box, which misses most of its own validation path (x 0..8 in, swing apex
// z = -4.8 in), so the default front box is x -2..10, y -16..-4, z -12..-3 in.
dsl::GridBoxConfig default_grid_box(const std::string& leg_type);

// Problems with the scenario's `ik:` block for these legs (unknown joints in stiffness_scale,
// missing or unfitting weights files), as diagnostics.
void check_ik_config(const dsl::LoadedScenario& loaded, const model::Model& model, const std::vector<std::string>& legs,
                     std::vector<Diagnostic>& diags);

// One solver per named leg, as the scenario's `ik:` block says (InputError if it does not fit).
ik::LegSolver make_leg_solver(const dsl::LoadedScenario& loaded, const model::Model& model, const model::LegModel& leg,
                              dsl::IkMethod method);

// ik_grid_<leg>.csv: one row per grid target with status, error and joint angles.
void write_grid_csv(const std::filesystem::path& path, const model::LegModel& leg, const std::vector<ik::GridPoint>& grid);

// Side and top views of a grid: targets solved on target against the rest (like figures 22-24).
std::filesystem::path write_grid_figure(TaskContext& ctx, const model::LegModel& leg, const std::vector<ik::GridPoint>& grid,
                                        const std::string& stem);

}  // namespace blaberus::tasks
