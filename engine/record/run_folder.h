#pragma once
// A run's output folder, output/<scenario>-<UTC YYYYmmddTHHMMSSZ>-<6 hex>/, and its manifest.
// A run never overwrites another: a new folder is claimed by mkdir itself (atomic: it fails if
// the name exists), never by checking first. manifest.json is rewritten atomically on every
// change, so it always says what the run is doing: running, complete, failed or interrupted.
//
//   auto run = RunFolder::create_new("output", "tripod_flat");
//   run.set_fields({{"scenario", resolved}, {"model_fingerprint", fp}, {"seed", 42}});
//   ... record into run.file("signals.csv"), plots into run.figures_dir() ...
//   run.complete();            // or run.fail(e.what()), run.interrupt()
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "record/report.h"

namespace blaberus::record {

enum class RunStatus { Running, Complete, Failed, Interrupted };
std::string_view to_string(RunStatus status);  // "running", "complete", "failed", "interrupted"

class RunFolder {
 public:
  using Clock = std::chrono::system_clock;
  using IdSource = std::function<std::uint32_t()>;  // the low 24 bits become the 6 hex digits

  // Creates output_root (and parents) if needed, then a fresh run folder inside it, retrying
  // with a new id when the name is taken. The scenario name is made path-safe (characters
  // other than A-Z a-z 0-9 _ - . become '_'). Throws RunError if no folder can be made.
  static RunFolder create_new(const std::filesystem::path& output_root, std::string_view scenario_name);
  // As above with the clock and ids given, for tests.
  static RunFolder create_new(const std::filesystem::path& output_root, std::string_view scenario_name,
                              Clock::time_point now, const IdSource& ids);
  // For --out DIR: creates DIR and its parents; an existing empty directory is accepted; an
  // existing non-empty one (or a file) is refused with InputError.
  static RunFolder create_exact(const std::filesystem::path& dir);
  // A folder that already holds a manifest (a study being resumed): status back to running, the
  // caller's fields to be set again. InputError when there is no manifest.json.
  static RunFolder reopen(const std::filesystem::path& dir);

  // One owner per folder: two copies would each rewrite the same manifest.
  RunFolder(RunFolder&&) = default;
  RunFolder& operator=(RunFolder&&) = default;
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  const std::filesystem::path& dir() const { return dir_; }
  std::string name() const { return dir_.filename().string(); }
  std::filesystem::path file(std::string_view name) const { return dir_ / name; }
  // Subfolders, created on first use.
  std::filesystem::path figures_dir() const { return subdir("figures"); }
  std::filesystem::path snapshots_dir() const { return subdir("snapshots"); }

  // Caller fields of the manifest (resolved scenario, model fingerprint, seed, ...), kept in the
  // order given and merged over earlier ones. `fields` must be an object; the engine's own keys
  // (run, status, error, engine_version, git_hash, start_time, end_time) throw invalid_argument.
  // (ordered_json so a braced list {{"a", 1}, {"b", 2}} keeps its order; a plain json converts.)
  void set_fields(const nlohmann::ordered_json& fields);
  void set_field(const std::string& key, const nlohmann::ordered_json& value);

  // Each records the end time and rewrites manifest.json; fail() records the error message.
  void complete();
  void fail(std::string_view error);
  void interrupt();

  RunStatus status() const { return status_; }
  const nlohmann::ordered_json& manifest() const { return manifest_; }

  void write_metrics(const std::vector<Metric>& metrics) const;  // metrics.json, atomically
  void write_report(const Report& report) const;                 // report.md, atomically

 private:
  RunFolder(std::filesystem::path dir, Clock::time_point start);
  std::filesystem::path subdir(const char* name) const;
  void finish(RunStatus status, std::string_view error);
  void write_manifest();

  std::filesystem::path dir_;
  Clock::time_point start_;
  RunStatus status_ = RunStatus::Running;
  std::string error_;
  std::string end_time_;
  nlohmann::ordered_json fields_ = nlohmann::ordered_json::object();
  nlohmann::ordered_json manifest_;
};

// UTC timestamps: "20240501T123456Z" (folder names) and "2024-05-01T12:34:56.789Z" (manifest).
std::string utc_compact(RunFolder::Clock::time_point t);
std::string utc_iso(RunFolder::Clock::time_point t);

}  // namespace blaberus::record
