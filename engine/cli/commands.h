#pragma once
#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>
#include <vector>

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
void add_signals_command(CLI::App& app);  // list a run's signals
void add_sheet_command(CLI::App& app);    // contact sheet of PNGs
void add_ik_command(CLI::App& app);  // ik solve, ik train

// `blaberus run` as a function (ik train runs its scenario the same way); returns the run folder.
struct RunArgs {
  std::string scenario;
  std::string out;
  std::string output_root = "output";
  std::vector<std::string> sets;
  bool quiet = false;          // nothing on success, no progress
  double progress_every = 5;   // seconds between progress lines when stderr is not a terminal
  bool dry_run = false;        // backend hardware: run the loop with every output held closed
  std::string replay_script;   // report.html loads this shared script (relative to the run folder); a study's variants
};
std::filesystem::path run_scenario(const RunArgs& args);
}  // namespace blaberus::cli
namespace blaberus::study {
struct StudyOptions;
}
namespace blaberus::cli {
// A study file as `blaberus run` and `blaberus study run` run it (stops on SIGINT/SIGTERM).
int run_study_file(const std::string& file, const study::StudyOptions& options);
void add_render_command(CLI::App& app);   // render a pose or a run moment
void add_meshes_command(CLI::App& app);   // meshes generate
void add_export_command(CLI::App& app);   // export urdf
void add_pneumatics_command(CLI::App& app);  // pneumatics fit
void add_study_command(CLI::App& app);    // study run, study merge
void add_hw_command(CLI::App& app);       // hw keygen (the hardware link's key)
void add_puppet_command(CLI::App& app);   // puppet record, plan, check

}  // namespace blaberus::cli
