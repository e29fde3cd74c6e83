#pragma once
// One variant as a separate process: `blaberus run BASE --set ... --out DIR --quiet`, its output
// in a log file. A crash, a PLplot exit or an abort in a variant ends that process only.
#include <sys/types.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "study/study_plan.h"

namespace blaberus::study {

// Where a study's pieces live inside its folder.
struct StudyLayout {
  std::filesystem::path dir;
  std::filesystem::path variant_dir(const Variant& v) const { return dir / "variants" / v.id; }
  std::filesystem::path log_file(const Variant& v) const { return dir / "logs" / (v.id + ".log"); }
  std::filesystem::path exit_file(const Variant& v) const { return dir / "logs" / (v.id + ".exit"); }
};

// The running executable (/proc/self/exe), which every variant process runs.
std::filesystem::path self_executable();

// The command line of a variant's run.
std::vector<std::string> variant_command(const StudyPlan& plan, const Variant& v, const StudyLayout& layout);

// Starts the variant's process (its folder removed first: a rerun starts clean); returns its pid.
// RunError when the process cannot be started.
pid_t start_variant(const StudyPlan& plan, const Variant& v, const StudyLayout& layout);

// Records a finished variant's exit status beside its log (merging copies it with the folder).
void write_exit_code(const StudyLayout& layout, const Variant& v, int exit_code);

// What became of a variant, read from its folder's manifest and its recorded exit status.
struct VariantOutcome {
  std::string status = "missing";  // complete | failed | interrupted | running | missing
  int exit_code = -1;              // -1: never finished (not run, or the study was killed)
  std::string message;             // the manifest's error, or the log's last line
  std::map<std::string, double> timing;  // the manifest's `timing` (wall seconds per phase), if any
};
VariantOutcome read_outcome(const StudyLayout& layout, const Variant& v);

// A waitpid status as an exit code the way a shell gives it (128 + signal for a signal).
int exit_code_of(int wait_status);

}  // namespace blaberus::study
