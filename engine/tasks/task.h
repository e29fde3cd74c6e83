#pragma once
// A scenario task (workspace sweep, later IK validation, walking, ...) runs inside a run
// folder with the compiled model; it writes its data, metrics, figures and report there.
#include <atomic>
#include <optional>

#include "common/progress.h"
#include "dsl/scenario.h"
#include "model/model.h"
#include "record/run_folder.h"
#include "seam/run_loop.h"

namespace blaberus::tasks {

// Where a run's wall time went, for the manifest's `timing` (a study's cost per variant: its
// setup against its stepping). A task that steps a plant says how long its setup and its stepping
// took; the rest of the task is analysis, figures and report.
struct TaskTiming {
  std::optional<double> setup_s, stepping_s;
};

struct TaskContext {
  const dsl::LoadedScenario& loaded;
  const model::Model& model;
  record::RunFolder& run;
  Progress& progress;
  const std::atomic<bool>& stop;  // set by SIGINT; a task checks it and returns early
  TaskTiming timing = {};
};

// The ROM set a scenario's task asks for ("" = the robot's default) and the key path that
// names it ("workspace.rom"), for error locations.
struct RomRequest {
  std::string set;
  std::string key;
};

// One row per task kind: the ROM set it asks for, its checks before a run folder exists (what
// the model compile cannot check: legs named by the task exist, ...), and its run. Adding a
// task is one row (task.cpp) and its file.
struct TaskEntry {
  dsl::TaskKind kind;
  RomRequest (*rom)(const dsl::Scenario& s);
  void (*validate)(const dsl::LoadedScenario& loaded, const model::Model& model);  // InputError if not runnable
  bool (*run)(TaskContext& ctx);  // false if it stopped early because `stop` was set
};
const TaskEntry& task_entry(dsl::TaskKind kind);

// Compiles the scenario's model (with the ROM set its task asks for) and checks the task against
// it: everything that can be wrong with the input, found before a run folder exists.
model::Model compile_and_validate(const dsl::LoadedScenario& loaded);

// Runs the scenario's task. Returns false if it stopped early because `stop` was set; throws
// RunError when the run failed (a fault, an exception in the loop), after writing what it has.
bool run_task(TaskContext& ctx);

// For tasks that run a plant, once their outputs are written: a run that faulted or failed
// throws RunError saying when and why, so the manifest says `failed` and the command exits 1.
void fail_if_not_finished(const seam::RunResult& result, const TaskContext& ctx);

// The tasks' own functions, named in the table.

bool run_pose(TaskContext& ctx);
void validate_pose(const dsl::LoadedScenario& loaded, const model::Model& model);
bool run_workspace(TaskContext& ctx);
void validate_workspace(const dsl::LoadedScenario& loaded, const model::Model& model);
bool run_ik_grid(TaskContext& ctx);
void validate_ik_grid(const dsl::LoadedScenario& loaded, const model::Model& model);
bool run_ik_train(TaskContext& ctx);
void validate_ik_train(const dsl::LoadedScenario& loaded, const model::Model& model);
bool run_ik_validation(TaskContext& ctx);
void validate_ik_validation(const dsl::LoadedScenario& loaded, const model::Model& model);

bool run_gait(TaskContext& ctx);
bool run_walking(TaskContext& ctx);
// The signals the walking task's metrics, figures and snapshots read back (kept in memory).
const std::vector<std::string>& walking_analysed_signals();
void validate_walking(const dsl::LoadedScenario& loaded, const model::Model& model);
void validate_gait(const dsl::LoadedScenario& loaded, const model::Model& model);

// Where `blaberus ik train` installs the weights.json an ik_train run writes.
std::filesystem::path ik_train_install_path(const dsl::LoadedScenario& loaded);
bool run_actuator_rig(TaskContext& ctx);
void validate_actuator_rig(const dsl::LoadedScenario& loaded, const model::Model& model);
bool run_force_map(TaskContext& ctx);
void validate_force_map(const dsl::LoadedScenario& loaded, const model::Model& model);
bool run_joint_step(TaskContext& ctx);
// Air walking without and with the tensioning reflex, at each collapse-force scale (seed 8.5.3).
bool run_tensioning_reflex(TaskContext& ctx);
void validate_tensioning_reflex(const dsl::LoadedScenario& loaded, const model::Model& model);
void validate_joint_step(const dsl::LoadedScenario& loaded, const model::Model& model);
// One pressure line's loop on a blocked chamber: steps against the full valve, tracking bandwidth.
bool run_pressure_step(TaskContext& ctx);
void validate_pressure_step(const dsl::LoadedScenario& loaded, const model::Model& model);

}  // namespace blaberus::tasks
