#include "tasks/task.h"

namespace blaberus::tasks {

SourceLoc source_of(const dsl::LoadedScenario& loaded, const std::string& key) {
  const SourceLoc loc = dsl::nearest_source(loaded.sources, key);
  return loc.file.empty() ? SourceLoc{loaded.file.string(), 0, 0} : loc;
}


RomRequest requested_rom(const dsl::Scenario& s) {
  switch (s.task) {
    case dsl::TaskKind::Workspace: return {s.workspace.rom, "workspace.rom"};
    case dsl::TaskKind::IkGrid: return {s.ik_grid.rom, "ik_grid.rom"};
    case dsl::TaskKind::IkTrain: return {s.ik_train.rom, "ik_train.rom"};
    case dsl::TaskKind::IkValidation: return {s.ik_validation.rom, "ik_validation.rom"};
    case dsl::TaskKind::ActuatorTestRig:
    case dsl::TaskKind::MuscleForceMap:
    case dsl::TaskKind::JointStep: return {};
    case dsl::TaskKind::Gait: return {s.gait.rom, "gait.rom"};
    case dsl::TaskKind::Walking: return {s.gait.rom, "gait.rom"};
  }
  return {};
}

void validate_task(const dsl::LoadedScenario& loaded, const model::Model& model) {
  switch (loaded.scenario.task) {
    case dsl::TaskKind::Workspace: validate_workspace(loaded, model); return;
    case dsl::TaskKind::IkGrid: validate_ik_grid(loaded, model); return;
    case dsl::TaskKind::IkTrain: validate_ik_train(loaded, model); return;
    case dsl::TaskKind::IkValidation: validate_ik_validation(loaded, model); return;
    case dsl::TaskKind::ActuatorTestRig: validate_actuator_rig(loaded); return;
    case dsl::TaskKind::MuscleForceMap: validate_force_map(loaded); return;
    case dsl::TaskKind::JointStep: validate_joint_step(loaded, model); return;
    case dsl::TaskKind::Gait: validate_gait(loaded, model); return;
    case dsl::TaskKind::Walking: validate_walking(loaded, model); return;
  }
}

model::Model compile_and_validate(const dsl::LoadedScenario& loaded) {
  const auto rom = requested_rom(loaded.scenario);
  auto m = model::compile_model(loaded.scenario.robot, rom.set, &loaded.sources, rom.key);
  validate_task(loaded, m);
  return m;
}

bool run_task(TaskContext& ctx) {
  switch (ctx.loaded.scenario.task) {
    case dsl::TaskKind::Workspace: return run_workspace(ctx);
    case dsl::TaskKind::IkGrid: return run_ik_grid(ctx);
    case dsl::TaskKind::IkTrain: return run_ik_train(ctx);
    case dsl::TaskKind::IkValidation: return run_ik_validation(ctx);
    case dsl::TaskKind::ActuatorTestRig: return run_actuator_rig(ctx);
    case dsl::TaskKind::MuscleForceMap: return run_force_map(ctx);
    case dsl::TaskKind::JointStep: return run_joint_step(ctx);
    case dsl::TaskKind::Gait: return run_gait(ctx);
    case dsl::TaskKind::Walking: return run_walking(ctx);
  }
  return true;
}

}  // namespace blaberus::tasks
