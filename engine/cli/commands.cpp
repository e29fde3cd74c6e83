#include "cli/commands.h"

namespace blaberus::cli {
namespace {
int g_exit = 0;
}

int exit_code() { return g_exit; }
void set_exit_code(int code) { g_exit = code; }

void register_commands(CLI::App& app) {
  add_run_command(app);
  add_fk_command(app);
  add_scenario_commands(app);
  add_plot_command(app);
  add_signals_command(app);
  add_sheet_command(app);
  add_ik_command(app);
  add_render_command(app);
  add_meshes_command(app);
  add_export_command(app);
  add_pneumatics_command(app);
  add_study_command(app);
  add_hw_command(app);
  add_puppet_command(app);
}

}  // namespace blaberus::cli
