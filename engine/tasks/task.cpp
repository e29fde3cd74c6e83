#include "tasks/task.h"

namespace blaberus::tasks {

std::string requested_rom(const dsl::Scenario& s) {
  switch (s.task) {
    case dsl::TaskKind::Workspace: return s.workspace.rom;
  }
  return {};
}

void validate_task(const dsl::LoadedScenario& loaded, const model::Model& model) {
  switch (loaded.scenario.task) {
    case dsl::TaskKind::Workspace: validate_workspace(loaded, model); return;
  }
}

bool run_task(TaskContext& ctx) {
  switch (ctx.loaded.scenario.task) {
    case dsl::TaskKind::Workspace: return run_workspace(ctx);
  }
  return true;
}

}  // namespace blaberus::tasks
