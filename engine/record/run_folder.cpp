#include "record/run_folder.h"

#include <fmt/format.h>

#include <ctime>
#include <random>
#include <stdexcept>
#include <system_error>

#include "common/atomic_file.h"
#include "common/errors.h"
#include "common/version.h"

namespace blaberus::record {
namespace fs = std::filesystem;
namespace {

constexpr int kMaxAttempts = 64;
constexpr const char* kReserved[] = {"run", "status", "error", "engine_version", "git_hash", "start_time", "end_time"};

std::tm utc_tm(RunFolder::Clock::time_point t) {
  const std::time_t secs = RunFolder::Clock::to_time_t(t);
  std::tm tm{};
  gmtime_r(&secs, &tm);
  return tm;
}

std::string path_safe(std::string_view name) {
  std::string s;
  for (char c : name) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
                    c == '-' || c == '.';
    s += ok ? c : '_';
  }
  while (!s.empty() && s.front() == '.') s.erase(s.begin());  // no hidden folders, no ".."
  return s.empty() ? "run" : s;
}

void check_not_reserved(const std::string& key) {
  for (const char* r : kReserved)
    if (key == r) throw std::invalid_argument("manifest field '" + key + "' is written by the engine");
}

}  // namespace

std::string_view to_string(RunStatus status) {
  switch (status) {
    case RunStatus::Running: return "running";
    case RunStatus::Complete: return "complete";
    case RunStatus::Failed: return "failed";
    case RunStatus::Interrupted: return "interrupted";
  }
  return "unknown";
}

std::string utc_compact(RunFolder::Clock::time_point t) {
  const std::tm tm = utc_tm(t);
  return fmt::format("{:04}{:02}{:02}T{:02}{:02}{:02}Z", tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday, tm.tm_hour,
                     tm.tm_min, tm.tm_sec);
}

std::string utc_iso(RunFolder::Clock::time_point t) {
  const std::tm tm = utc_tm(t);
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(t.time_since_epoch()).count() % 1000;
  return fmt::format("{:04}-{:02}-{:02}T{:02}:{:02}:{:02}.{:03}Z", tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday,
                     tm.tm_hour, tm.tm_min, tm.tm_sec, ms < 0 ? ms + 1000 : ms);
}

RunFolder::RunFolder(fs::path dir, Clock::time_point start) : dir_(std::move(dir)), start_(start) {
  write_manifest();  // a folder is never without a manifest saying what it is
}

RunFolder RunFolder::create_new(const fs::path& output_root, std::string_view scenario_name) {
  std::random_device rd;
  return create_new(output_root, scenario_name, Clock::now(), [&rd] { return static_cast<std::uint32_t>(rd()); });
}

RunFolder RunFolder::create_new(const fs::path& output_root, std::string_view scenario_name, Clock::time_point now,
                                const IdSource& ids) {
  std::error_code ec;
  fs::create_directories(output_root, ec);
  if (ec) throw RunError(fmt::format("cannot create output folder '{}': {}", output_root.string(), ec.message()));
  const std::string stem = path_safe(scenario_name) + "-" + utc_compact(now) + "-";
  for (int attempt = 0; attempt < kMaxAttempts; ++attempt) {
    const fs::path dir = output_root / fmt::format("{}{:06x}", stem, ids() & 0xffffffu);
    // mkdir is the claim: it fails when the name exists, so two runs can never share a folder.
    if (fs::create_directory(dir, ec)) return RunFolder(dir, now);
    if (ec && ec != std::errc::file_exists)
      throw RunError(fmt::format("cannot create run folder '{}': {}", dir.string(), ec.message()));
  }
  throw RunError(fmt::format("no free run folder name in '{}' after {} attempts", output_root.string(), kMaxAttempts));
}

RunFolder RunFolder::create_exact(const fs::path& requested) {
  fs::path dir = requested.lexically_normal();
  if (dir.filename().empty()) dir = dir.parent_path();  // "out/" names the folder "out"
  std::error_code ec;
  if (dir.has_parent_path()) {
    fs::create_directories(dir.parent_path(), ec);
    if (ec) throw InputError(fmt::format("cannot create output folder '{}': {}", dir.parent_path().string(), ec.message()));
  }
  if (!fs::create_directory(dir, ec)) {
    if (ec && ec != std::errc::file_exists)
      throw InputError(fmt::format("cannot create output folder '{}': {}", dir.string(), ec.message()));
    if (!fs::is_directory(dir, ec)) throw InputError(fmt::format("--out '{}' exists and is not a folder", dir.string()));
    if (!fs::is_empty(dir, ec))
      throw InputError(fmt::format("--out '{}' exists and is not empty (a run never overwrites another; "
                                   "choose a new folder or empty this one)",
                                   dir.string()));
  }
  return RunFolder(dir, Clock::now());
}

RunFolder RunFolder::reopen(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_regular_file(dir / "manifest.json", ec))
    throw InputError(fmt::format("'{}' has no manifest.json: nothing to resume there", dir.string()));
  return RunFolder(dir, Clock::now());
}

fs::path RunFolder::subdir(const char* name) const {
  const fs::path p = dir_ / name;
  std::error_code ec;
  fs::create_directories(p, ec);
  if (ec) throw RunError(fmt::format("cannot create '{}': {}", p.string(), ec.message()));
  return p;
}

void RunFolder::set_fields(const nlohmann::ordered_json& fields) {
  if (!fields.is_object()) throw std::invalid_argument("RunFolder::set_fields: fields must be a JSON object");
  for (const auto& [key, value] : fields.items()) check_not_reserved(key);
  for (const auto& [key, value] : fields.items()) fields_[key] = value;
  write_manifest();
}

void RunFolder::set_field(const std::string& key, const nlohmann::ordered_json& value) {
  check_not_reserved(key);
  fields_[key] = value;
  write_manifest();
}

void RunFolder::complete() { finish(RunStatus::Complete, {}); }
void RunFolder::fail(std::string_view error) { finish(RunStatus::Failed, error.empty() ? "unknown error" : error); }
void RunFolder::interrupt() { finish(RunStatus::Interrupted, {}); }

void RunFolder::finish(RunStatus status, std::string_view error) {
  status_ = status;
  error_ = std::string(error);
  end_time_ = utc_iso(Clock::now());
  write_manifest();
}

void RunFolder::write_manifest() {
  nlohmann::ordered_json m;
  m["run"] = name();
  m["status"] = to_string(status_);
  if (status_ == RunStatus::Failed) m["error"] = error_;
  m["engine_version"] = kEngineVersion;
  m["git_hash"] = kGitHash;
  m["start_time"] = utc_iso(start_);
  m["end_time"] = end_time_.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(end_time_);
  for (const auto& [key, value] : fields_.items()) m[key] = value;
  // Error messages may carry bytes of a user's file name: replace invalid UTF-8, never throw here.
  write_file_atomic(dir_ / "manifest.json", m.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  manifest_ = std::move(m);
}

void RunFolder::write_metrics(const std::vector<Metric>& metrics) const {
  write_file_atomic(dir_ / "metrics.json",
                    metrics_json(metrics).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

// Every report starts its "Run" list with what the manifest knows: the scenario file and the
// --set overrides, so a figure in a paper can be traced to the command that made it.
void RunFolder::write_report(const Report& report) const {
  Report r = report;
  std::vector<std::pair<std::string, std::string>> facts;
  if (fields_.contains("scenario_file") && fields_.at("scenario_file").is_string())
    facts.emplace_back("scenario", "`" + fields_.at("scenario_file").get<std::string>() + "`");
  if (fields_.contains("overrides") && fields_.at("overrides").is_array()) {
    std::string sets;
    for (const auto& o : fields_.at("overrides"))
      if (o.is_string()) sets += (sets.empty() ? "" : ", ") + std::string("`--set ") + o.get<std::string>() + "`";
    facts.emplace_back("overrides", sets.empty() ? "none" : sets);
  }
  r.facts.insert(r.facts.begin(), facts.begin(), facts.end());
  write_file_atomic(dir_ / "report.md", render_report(r));
}

}  // namespace blaberus::record
