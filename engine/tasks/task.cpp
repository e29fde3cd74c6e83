#include "tasks/task.h"

namespace blaberus::tasks {

RomRequest requested_rom(const dsl::Scenario& s) {
  switch (s.task) {
    case dsl::TaskKind::Workspace: return {s.workspace.rom, "workspace.rom"};
  }
  return {};
}

void validate_task(const dsl::LoadedScenario& loaded, const model::Model& model) {
  switch (loaded.scenario.task) {
    case dsl::TaskKind::Workspace: validate_workspace(loaded, model); return;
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
  }
  return true;
}

}  // namespace blaberus::tasks
