#pragma once
#include <CLI/CLI.hpp>

namespace blaberus::cli {

// Adds every subcommand to `app`; the chosen one runs from its parse callback.
void register_commands(CLI::App& app);
// The exit code the command that ran asked for (0 unless it reported a problem itself).
int exit_code();
void set_exit_code(int code);

void add_fk_command(CLI::App& app);
void add_scenario_commands(CLI::App& app);  // validate, resolve, schema
void add_run_command(CLI::App& app);
void add_plot_command(CLI::App& app);
void add_pneumatics_command(CLI::App& app);  // pneumatics fit

}  // namespace blaberus::cli
