// blaberus run: load a scenario, compile its model, run its task into a run folder.
#include <atomic>
#include <chrono>
#include <csignal>
#include <fmt/format.h>
#include <iostream>

#include "cli/commands.h"
#include "common/version.h"
#include "dsl/scenario.h"
#include "html/run_report_html.h"
#include "model/model.h"
#include "record/run_folder.h"
#include "study/study_runner.h"
#include "tasks/task.h"

namespace blaberus::cli {
namespace {

std::atomic<bool> g_stop{false};
// Ctrl-C, and SIGTERM from Slurm, CI or `timeout`: the run stops at the next control tick,
// closes its files, writes its report and is marked interrupted.
extern "C" void on_stop_signal(int) { g_stop = true; }

// report.html beside report.md. It is derived from the files the run wrote, so a page that
// cannot be written is a warning, never a failed run.
void write_report_html(const record::RunFolder& run, const dsl::Scenario& s, const RunArgs& a) {
  if (!s.output.html_report || !std::filesystem::exists(run.dir() / "report.md")) return;
  try {
    html::RunPageOptions o;
    o.shared_script = a.replay_script;
    const auto sum = html::write_run_report_html(run.dir(), o);
    for (const auto& n : sum.notes) fmt::print(stderr, "warning: report.html: {}\n", n);
    if (!sum.script_present && a.replay_script.empty())
      fmt::print(stderr, "warning: report.html has no 3-D replay script: run bash engine/tools/install-web.sh\n");
  } catch (const std::exception& e) {
    fmt::print(stderr, "warning: report.html not written: {}\n", e.what());
  }
}

}  // namespace

// The manifest's `timing`: wall seconds of loading (scenario, model), the task's setup and
// stepping where it says, the rest of the task (analysis, figures, report.md), report.html.
void write_timing(record::RunFolder& run, double load_s, double task_s, const tasks::TaskTiming& t, double html_s) {
  nlohmann::ordered_json j{{"load_s", load_s}};
  double rest = task_s;
  if (t.setup_s) j["setup_s"] = *t.setup_s, rest -= *t.setup_s;
  if (t.stepping_s) j["stepping_s"] = *t.stepping_s, rest -= *t.stepping_s;
  j["analysis_s"] = std::max(0.0, rest);
  j["report_html_s"] = html_s;
  run.set_field("timing", j);
}

std::filesystem::path run_scenario(const RunArgs& a) {
  using Clock = std::chrono::steady_clock;
  const auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  const auto t0 = Clock::now();
  std::vector<dsl::Override> overrides;
  for (const auto& s : a.sets) overrides.push_back(dsl::parse_override(s));
  if (a.dry_run) overrides.push_back(dsl::parse_override("hardware.dry_run=true"));
  // Everything that can be wrong with the input is found before a run folder exists.
  const auto loaded = dsl::load_scenario(a.scenario, overrides);
  const auto model = tasks::compile_and_validate(loaded);

  auto run = a.out.empty() ? record::RunFolder::create_new(a.output_root, loaded.scenario.name)
                           : record::RunFolder::create_exact(a.out);
  run.set_fields({{"scenario_file", a.scenario},
                  {"overrides", a.sets},
                  {"model_fingerprint", model.fingerprint},
                  {"rom_set", model.rom_set},
                  {"seed", loaded.scenario.seed},
                  {"scenario", dsl::resolved_json(loaded.scenario)}});
  if (!a.quiet) fmt::print("run {}: {}\n", loaded.scenario.name, run.dir().string());
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  Progress progress(a.quiet ? Progress::Mode::Off : Progress::Mode::Auto, std::chrono::duration<double>(a.progress_every));
  tasks::TaskContext ctx{loaded, model, run, progress, g_stop};
  const double load_s = since(t0);
  try {
    const auto task0 = Clock::now();
    const bool finished = tasks::run_task(ctx);
    const double task_s = since(task0);
    if (!finished || g_stop) {
      run.interrupt();
      write_report_html(run, loaded.scenario, a);
      throw RunError("interrupted; partial results are in " + run.dir().string());
    }
    const auto html0 = Clock::now();
    write_report_html(run, loaded.scenario, a);
    write_timing(run, load_s, task_s, ctx.timing, since(html0));
    run.complete();
  } catch (const RunError& e) {
    if (run.status() == record::RunStatus::Running) {
      run.fail(e.what());
      write_report_html(run, loaded.scenario, a);
    }
    throw;
  } catch (const std::exception& e) {
    run.fail(e.what());
    write_report_html(run, loaded.scenario, a);
    throw RunError(e.what());
  }
  if (!a.quiet) fmt::print("complete: {}/report.md\n", run.dir().string());
  return run.dir();
}

void add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  auto* c = app.add_subcommand("run", "Run a scenario; results go to a new folder under output/ (or --out DIR).\n"
                                      "Example: blaberus run scenarios/workspace_front.yaml --set workspace.samples_per_joint=7");
  c->add_option("scenario", args->scenario, "scenario file")->required()->check(CLI::ExistingFile);
  c->add_option("--out", args->out, "write the run into exactly this folder (created; refused if not empty)");
  c->add_option("--output-root", args->output_root, "where new run folders are made")->capture_default_str();
  c->add_option("--set", args->sets, "override a key: --set key.path=value (repeatable)");
  c->add_flag("--dry-run", args->dry_run, "backend hardware: run the whole loop against the board and log what would be sent, every valve held closed");
  c->add_flag("--quiet", args->quiet, "print nothing on success (and no progress)");
  // A study's variants share one copy of the replay script in the study folder.
  c->add_option("--replay-script", args->replay_script, "report.html loads this script, relative to the run folder, instead of a copy")
      ->group("");
  c->add_option("--progress-every", args->progress_every,
                "seconds between progress lines when stderr is not a terminal (a log, a batch job)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 86400.0));
  c->callback([args] {
    // A study file runs as `blaberus study run` does with its defaults.
    if (study::is_study_file(args->scenario)) {
      if (!args->sets.empty())
        throw InputError(SourceLoc{"--set", 0, 0}, "", "a study takes no --set", "put settings for every variant in the study's `set:`");
      study::StudyOptions o;
      o.out = args->out;
      o.output_root = args->output_root;
      o.quiet = args->quiet;
      o.progress_every = args->progress_every;
      set_exit_code(run_study_file(args->scenario, o));
      return;
    }
    run_scenario(*args);
  });
}

}  // namespace blaberus::cli
