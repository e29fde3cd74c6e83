// blaberus study run | merge: design-variant studies (engine/study). `blaberus run STUDY.yaml`
// runs a study with the defaults; `blaberus validate STUDY.yaml` checks every variant.
#include <atomic>
#include <csignal>
#include <fmt/format.h>

#include "cli/commands.h"
#include "study/study_mpi.h"
#include "study/study_runner.h"

namespace blaberus::cli {
namespace {

std::atomic<bool> g_study_stop{false};
extern "C" void on_study_signal(int) { g_study_stop = true; }

struct StudyArgs {
  std::string file;
  std::string out;
  std::string output_root = "output";
  int jobs = 0;
  bool resume = false;
  std::string shard;
  bool yes = false;
  bool quiet = false;
  bool mpi = false;
  double progress_every = 5;
  std::vector<std::string> set;     // --set for every variant
  std::vector<int> variants;        // --variants: keep these
  std::vector<std::string> shards;  // merge
};

study::StudyOptions options(const StudyArgs& a) {
  study::StudyOptions o;
  o.out = a.out;
  o.output_root = a.output_root;
  o.jobs = a.jobs;
  o.resume = a.resume;
  if (!a.shard.empty()) study::parse_shard(a.shard, o.shard, o.shards);
  o.yes = a.yes;
  o.quiet = a.quiet;
  o.progress_every = a.progress_every;
  o.stop = &g_study_stop;
  for (const auto& kv : a.set) o.tweaks.set.push_back(dsl::parse_override(kv));
  o.tweaks.only = a.variants;
  return o;
}

}  // namespace

int run_study_file(const std::string& file, const study::StudyOptions& given) {
  study::StudyOptions o = given;
  o.stop = &g_study_stop;
  std::signal(SIGINT, on_study_signal);
  std::signal(SIGTERM, on_study_signal);
  return study::run_study(file, o);
}

void add_study_command(CLI::App& app) {
  auto args = std::make_shared<StudyArgs>();
  auto* c = app.add_subcommand("study", "Design-variant studies: run one (every core, resumable, sharded, MPI) or merge shard folders.\n"
                                        "Example: blaberus study run scenarios/studies/gains.yaml --jobs 2");
  c->require_subcommand(1);
  auto* r = c->add_subcommand("run", "Run every variant of a study file (task: study) as its own process; summary.csv, summary.md, figures.\n"
                                     "Example: blaberus study run scenarios/studies/gains.yaml --out output/gains --jobs 2");
  r->add_option("study", args->file, "study file (task: study)")->required()->check(CLI::ExistingFile);
  r->add_option("--out", args->out, "the study folder (created; refused if not empty, unless --resume)");
  r->add_option("--output-root", args->output_root, "where a new study folder is made without --out")->capture_default_str();
  r->add_option("--jobs", args->jobs, "variant processes at a time (default: one per core)")->check(CLI::Range(1, 4096));
  r->add_flag("--resume", args->resume, "--out names an interrupted run of this study: run only what is missing or failed");
  r->add_option("--shard", args->shard, "I/N: run every N-th variant from the I-th (a Slurm array task: $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT)");
  r->add_flag("--yes", args->yes, "run even when the study has more variants than study.max_variants");
  r->add_flag("--mpi", args->mpi, "under mpirun: ranks take variants as they free up, rank 0 writes the summary");
  r->add_option("--set", args->set, "KEY=VALUE for every variant, after the study's own set (e.g. a shorter walking.duration)");
  r->add_option("--variants", args->variants, "run only the variants of these indices (study.json's order), renumbered from 0")->delimiter(',');
  r->add_flag("--quiet", args->quiet, "no progress lines");
  r->add_option("--progress-every", args->progress_every, "seconds between progress lines")->capture_default_str()->check(CLI::Range(0.0, 86400.0));
  r->callback([args] {
    study::StudyOptions o = options(*args);
    std::signal(SIGINT, on_study_signal);
    std::signal(SIGTERM, on_study_signal);
    set_exit_code(args->mpi ? study::run_study_mpi(args->file, o) : study::run_study(args->file, o));
  });
  auto* m = c->add_subcommand("merge", "Join the shard folders of one study into one folder and one summary.\n"
                                       "Example: blaberus study merge --out output/gains output/gains-shard-*");
  m->add_option("--out", args->out, "the merged study folder (created; refused if not empty)")->required();
  m->add_option("shards", args->shards, "shard folders (study run --shard I/N --out ...)")->required()->check(CLI::ExistingDirectory);
  m->callback([args] {
    std::vector<std::filesystem::path> dirs(args->shards.begin(), args->shards.end());
    set_exit_code(study::merge_study(args->out, dirs));
  });
}

}  // namespace blaberus::cli
