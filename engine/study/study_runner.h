#pragma once
// Running a study: every variant checked before anything runs, a study folder with study.json
// (the plan), manifest.json (running, complete, failed or interrupted, like a run's),
// variants/<id>/ (each a full run with its own manifest), logs/<id>.log and .exit, and the
// summary (study_summary.h). Variants run as separate processes, `jobs` at a time; `--shard I/N`
// runs every N-th variant (a Slurm array task each), `merge_study` joins shard folders, and with
// MPI (study_mpi.h) ranks take variants as they free up.
#include <atomic>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "record/run_folder.h"
#include "study/study_plan.h"
#include "study/variant_process.h"

namespace blaberus::study {

struct StudyOptions {
  std::filesystem::path out;                  // the study folder; empty: a new one under output_root
  std::filesystem::path output_root = "output";
  int jobs = 0;                               // variant processes at a time; 0: one per core
  bool resume = false;                        // `out` holds this study: run what is missing or failed
  int shard = 0, shards = 1;                  // run the variants whose index % shards == shard
  bool yes = false;                           // allow more variants than study.max_variants
  bool quiet = false;                         // no progress lines
  double progress_every = 5;                  // [s] between progress lines while variants run
  const std::atomic<bool>* stop = nullptr;    // set by SIGINT/SIGTERM: stop the running variants
  StudyTweaks tweaks;                         // --set and --variants of `study run`
};

// Parses "I/N" (0 <= I < N). InputError naming --shard otherwise.
void parse_shard(const std::string& text, int& shard, int& shards);

// Loads the study and checks every variant (InputError, exit 2, before any folder exists).
StudyPlan checked_study(const std::filesystem::path& file, bool allow_many, const StudyTweaks& tweaks = {});

// The folder a study run writes: created (or, resuming, reopened after checking it holds the same
// study) with study.json written. Returns the variants this run must run.
struct PreparedStudy {
  StudyLayout layout;
  std::unique_ptr<record::RunFolder> folder;  // the study's own manifest
  std::vector<int> mine;     // this shard's variants
  std::vector<int> to_run;   // of those, what is not complete yet
};
PreparedStudy prepare_study_folder(const StudyPlan& plan, const StudyOptions& o);

// Runs `to_run` as local processes, `jobs` at a time, with progress lines on stderr.
void run_local(const StudyPlan& plan, const StudyLayout& layout, const std::vector<int>& to_run, const StudyOptions& o);

// Writes the summary and the study's final manifest; the exit code: 0 when every variant of
// `mine` completed, 1 otherwise (failed, interrupted or not run).
int finish_study(const StudyPlan& plan, PreparedStudy& prepared, bool interrupted);

// The whole local study: checked_study, prepare, run_local, finish. Returns the exit code.
int run_study(const std::filesystem::path& file, const StudyOptions& o);

// Joins shard folders of one study into `out` (copies of their variants and logs) and writes the
// summary over every variant; a variant no shard ran is "missing". Returns the exit code.
int merge_study(const std::filesystem::path& out, const std::vector<std::filesystem::path>& shards);

}  // namespace blaberus::study
