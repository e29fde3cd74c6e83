#pragma once
// A scenario task (workspace sweep, later IK validation, walking, ...) runs inside a run
// folder with the compiled model; it writes its data, metrics, figures and report there.
#include <atomic>

#include "common/progress.h"
#include "dsl/scenario.h"
#include "model/model.h"
#include "record/run_folder.h"

namespace blaberus::tasks {

struct TaskContext {
  const dsl::LoadedScenario& loaded;
  const model::Model& model;
  record::RunFolder& run;
  Progress& progress;
  const std::atomic<bool>& stop;  // set by SIGINT; a task checks it and returns early
};

// Where `key` (or the nearest enclosing key written in a file) was written, for error
// messages; the scenario file if none was.
SourceLoc source_of(const dsl::LoadedScenario& loaded, const std::string& key);

// The ROM set a scenario's task asks for ("" = the robot's default) and the key path that
// names it ("workspace.rom"), for error locations.
struct RomRequest {
  std::string set;
  std::string key;
};
RomRequest requested_rom(const dsl::Scenario& s);

// Checks what the model compile cannot (legs named by the task exist, ...). InputError if not.
void validate_task(const dsl::LoadedScenario& loaded, const model::Model& model);

// Compiles the scenario's model (with the ROM set its task asks for) and checks the task against
// it: everything that can be wrong with the input, found before a run folder exists.
model::Model compile_and_validate(const dsl::LoadedScenario& loaded);

// Runs the scenario's task. Returns false if it stopped early because `stop` was set.
bool run_task(TaskContext& ctx);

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
void validate_walking(const dsl::LoadedScenario& loaded, const model::Model& model);
void validate_gait(const dsl::LoadedScenario& loaded, const model::Model& model);

// Where `blaberus ik train` installs the weights.json an ik_train run writes.
std::filesystem::path ik_train_install_path(const dsl::LoadedScenario& loaded);
bool run_actuator_rig(TaskContext& ctx);
void validate_actuator_rig(const dsl::LoadedScenario& loaded);
bool run_force_map(TaskContext& ctx);
void validate_force_map(const dsl::LoadedScenario& loaded);
bool run_joint_step(TaskContext& ctx);
void validate_joint_step(const dsl::LoadedScenario& loaded, const model::Model& model);

}  // namespace blaberus::tasks
