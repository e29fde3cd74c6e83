#include "tasks/task.h"

#include <fmt/format.h>

#include <array>
#include <stdexcept>

#include "common/errors.h"

namespace blaberus::tasks {
namespace {

RomRequest no_rom(const dsl::Scenario&) { return {}; }

const std::array<TaskEntry, 12> kTasks{{
    {dsl::TaskKind::Workspace, [](const dsl::Scenario& s) { return RomRequest{s.workspace.rom, "workspace.rom"}; }, validate_workspace, run_workspace},
    {dsl::TaskKind::IkGrid, [](const dsl::Scenario& s) { return RomRequest{s.ik_grid.rom, "ik_grid.rom"}; }, validate_ik_grid, run_ik_grid},
    {dsl::TaskKind::IkTrain, [](const dsl::Scenario& s) { return RomRequest{s.ik_train.rom, "ik_train.rom"}; }, validate_ik_train, run_ik_train},
    {dsl::TaskKind::IkValidation, [](const dsl::Scenario& s) { return RomRequest{s.ik_validation.rom, "ik_validation.rom"}; },
     validate_ik_validation, run_ik_validation},
    {dsl::TaskKind::ActuatorTestRig, no_rom, validate_actuator_rig, run_actuator_rig},
    {dsl::TaskKind::MuscleForceMap, no_rom, validate_force_map, run_force_map},
    {dsl::TaskKind::JointStep, no_rom, validate_joint_step, run_joint_step},
    {dsl::TaskKind::PressureStep, no_rom, validate_pressure_step, run_pressure_step},
    {dsl::TaskKind::Gait, [](const dsl::Scenario& s) { return RomRequest{s.gait.rom, "gait.rom"}; }, validate_gait, run_gait},
    {dsl::TaskKind::Walking, [](const dsl::Scenario& s) { return RomRequest{s.gait.rom, "gait.rom"}; }, validate_walking, run_walking},
    {dsl::TaskKind::TensioningReflex, [](const dsl::Scenario& s) { return RomRequest{s.gait.rom, "gait.rom"}; }, validate_tensioning_reflex,
     run_tensioning_reflex},
    {dsl::TaskKind::Pose, no_rom, validate_pose, run_pose},
}};

}  // namespace

const TaskEntry& task_entry(dsl::TaskKind kind) {
  for (const auto& t : kTasks)
    if (t.kind == kind) return t;
  throw std::logic_error("task " + std::string(dsl::enum_name(kind)) + " has no entry in the task table");
}

model::Model compile_and_validate(const dsl::LoadedScenario& loaded) {
  const auto& task = task_entry(loaded.scenario.task);
  const auto rom = task.rom(loaded.scenario);
  auto m = model::compile_model(loaded.scenario.robot, rom.set, &loaded.sources, rom.key);
  task.validate(loaded, m);
  return m;
}

bool run_task(TaskContext& ctx) { return task_entry(ctx.loaded.scenario.task).run(ctx); }

void fail_if_not_finished(const seam::RunResult& result, const TaskContext& ctx) {
  using seam::RunStatus;
  if (result.status != RunStatus::Faulted && result.status != RunStatus::Failed) return;
  const std::string why = result.status == RunStatus::Faulted && !result.faults.empty()
                              ? "on a fault (" + result.faults.front().str() + ")"
                              : "on an error: " + result.error;
  throw RunError(fmt::format("the run stopped {}; what it recorded until then is in {}", why, ctx.run.dir().string()));
}

}  // namespace blaberus::tasks
