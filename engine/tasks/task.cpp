#include "tasks/task.h"

namespace blaberus::tasks {

std::string requested_rom(const dsl::Scenario& s) {
  switch (s.task) {
    case dsl::TaskKind::Workspace: return s.workspace.rom;
  }
  return {};
}

std::string requested_rom_key(const dsl::Scenario& s) {
  switch (s.task) {
    case dsl::TaskKind::Workspace: return "workspace.rom";
  }
  return {};
}

void validate_task(const dsl::LoadedScenario& loaded, const model::Model& model) {
  switch (loaded.scenario.task) {
    case dsl::TaskKind::Workspace: validate_workspace(loaded, model); return;
  }
}

model::Model compile_and_validate(const dsl::LoadedScenario& loaded) {
  const auto& s = loaded.scenario;
  auto m = model::compile_model(s.robot, requested_rom(s), &loaded.sources, requested_rom_key(s));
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
