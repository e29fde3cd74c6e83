#include "study/study_runner.h"

#include <fmt/format.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "common/atomic_file.h"
#include "common/errors.h"
#include "html/replay_script.h"
#include "study/study_summary.h"
#include "tasks/task.h"

namespace blaberus::study {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

nlohmann::ordered_json plan_json(const StudyPlan& plan, const StudyOptions& o) {
  nlohmann::ordered_json j;
  j["study"] = plan.name;
  j["study_file"] = plan.file.string();
  j["base"] = plan.base.string();
  j["seed"] = plan.seed;
  j["fingerprint"] = plan.fingerprint;
  j["shard"] = fmt::format("{}/{}", o.shard, o.shards);
  j["swept_keys"] = plan.swept_keys;
  j["metrics"] = plan.metrics;
  // What `study run` added on its command line, so that `study merge` rebuilds the same plan.
  j["command_line"] = {{"set", nlohmann::ordered_json::array()}, {"variants", o.tweaks.only}};
  for (const auto& s : o.tweaks.set) j["command_line"]["set"].push_back(s.path + "=" + s.value);
  j["variants"] = nlohmann::ordered_json::array();
  for (const auto& v : plan.variants) {
    nlohmann::ordered_json settings = nlohmann::ordered_json::object();
    for (const auto& s : v.settings) settings[s.key] = s.value;
    j["variants"].push_back({{"index", v.index}, {"id", v.id}, {"settings", settings}, {"seed", v.seed}, {"in_this_folder", v.index % o.shards == o.shard}});
  }
  return j;
}

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(fmt::format("'{}' is missing: not a study folder", file.string()));
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw InputError(fmt::format("'{}' is not valid JSON: {}", file.string(), e.what()));
  }
}

std::string eta_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  if (seconds < 90) return fmt::format("{:.0f} s", seconds);
  if (seconds < 5400) return fmt::format("{:.0f} min", seconds / 60);
  return fmt::format("{:.1f} h", seconds / 3600);
}

}  // namespace

void parse_shard(const std::string& text, int& shard, int& shards) {
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t a = 0, b = 0;
    shard = std::stoi(text.substr(0, slash), &a);
    shards = std::stoi(text.substr(slash + 1), &b);
    if (a != slash || b != text.size() - slash - 1) throw std::invalid_argument("trailing text");
  } catch (const std::exception&) {
    throw InputError(SourceLoc{"--shard", 0, 0}, "", "'" + text + "' is not I/N", "for example --shard 0/4 (Slurm: --shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT)");
  }
  if (shards < 1 || shard < 0 || shard >= shards)
    throw InputError(SourceLoc{"--shard", 0, 0}, "", fmt::format("shard {} of {} does not exist", shard, shards), "0 <= I < N");
}

StudyPlan checked_study(const fs::path& file, bool allow_many, const StudyTweaks& tweaks) {
  StudyPlan plan = load_study(file, tweaks);
  if (static_cast<int>(plan.variants.size()) > plan.max_variants && !allow_many)
    throw InputError(plan.limit_loc.line > 0 ? plan.limit_loc : SourceLoc{file.string(), 0, 0}, "study.max_variants",
                     fmt::format("the study has {} variants, more than max_variants ({})", plan.variants.size(), plan.max_variants),
                     "raise study.max_variants, or pass --yes to run them all");
  validate_variants(plan, [](const dsl::LoadedScenario& loaded) { tasks::compile_and_validate(loaded); });
  return plan;
}

PreparedStudy prepare_study_folder(const StudyPlan& plan, const StudyOptions& o) {
  PreparedStudy p;
  const auto plan_j = plan_json(plan, o);
  if (o.resume) {
    if (o.out.empty()) throw InputError(SourceLoc{"--resume", 0, 0}, "", "--resume needs the study's folder", "--resume --out output/STUDY-...");
    const auto old = read_json(o.out / "study.json");
    if (old.value("fingerprint", "") != plan.fingerprint)
      throw InputError(fmt::format("'{}' holds another study (or this one changed since): fingerprint {} there, {} now", o.out.string(),
                                   old.value("fingerprint", "?"), plan.fingerprint));
    if (old.value("shard", "") != plan_j["shard"].get<std::string>())
      throw InputError(fmt::format("'{}' holds shard {}, not {}", o.out.string(), old.value("shard", "?"), plan_j["shard"].get<std::string>()));
    p.folder = std::make_unique<record::RunFolder>(record::RunFolder::reopen(o.out));
  } else {
    p.folder = std::make_unique<record::RunFolder>(o.out.empty() ? record::RunFolder::create_new(o.output_root, plan.name)
                                                                 : record::RunFolder::create_exact(o.out));
  }
  p.layout.dir = p.folder->dir();
  write_file_atomic(p.layout.dir / "study.json", plan_j.dump(2) + "\n");
  html::copy_replay_script(p.layout.dir);  // before the variants: their report.html pages load it
  p.folder->set_fields({{"task", "study"},
                        {"study_file", plan.file.string()},
                        {"fingerprint", plan.fingerprint},
                        {"shard", plan_j["shard"]},
                        {"variants", static_cast<int>(plan.variants.size())}});
  for (const auto& v : plan.variants) {
    if (v.index % o.shards != o.shard) continue;
    p.mine.push_back(v.index);
    if (!o.resume || read_outcome(p.layout, v).status != "complete") p.to_run.push_back(v.index);
  }
  return p;
}

void run_local(const StudyPlan& plan, const StudyLayout& layout, const std::vector<int>& to_run, const StudyOptions& o) {
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  std::map<pid_t, int> running;  // pid -> variant index
  std::size_t next = 0;
  int done = 0, failed = 0;
  const auto t0 = Clock::now();
  auto last_line = t0;
  auto progress = [&](bool force) {
    if (o.quiet) return;
    const auto now = Clock::now();
    if (!force && std::chrono::duration<double>(now - last_line).count() < o.progress_every) return;
    last_line = now;
    const double elapsed = std::chrono::duration<double>(now - t0).count();
    const int finished = done + failed;
    const double eta = finished > 0 ? elapsed / finished * static_cast<double>(to_run.size() - finished) : NAN;
    fmt::print(stderr, "study {}: {}/{} done, {} failed, {} running, elapsed {}, ETA {}\n", plan.name, done, to_run.size(), failed,
               running.size(), eta_text(elapsed), eta_text(eta));
  };
  bool stopping = false;
  while (next < to_run.size() || !running.empty()) {
    if (o.stop && *o.stop && !stopping) {
      stopping = true;  // each variant stops at its next tick and marks itself interrupted
      for (const auto& [pid, i] : running) kill(pid, SIGTERM);
    }
    while (!stopping && next < to_run.size() && static_cast<int>(running.size()) < jobs) {
      const int i = to_run[next++];
      running[start_variant(plan, plan.variants[static_cast<std::size_t>(i)], layout)] = i;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, running.empty() ? 0 : WNOHANG);
    if (pid > 0 && running.count(pid)) {
      const auto& v = plan.variants[static_cast<std::size_t>(running[pid])];
      running.erase(pid);
      write_exit_code(layout, v, exit_code_of(status));
      (read_outcome(layout, v).status == "complete" ? done : failed)++;
      progress(true);
      continue;
    }
    if (pid < 0 && errno == ECHILD) break;
    if (stopping && next < to_run.size() && running.empty()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    progress(false);
  }
}

int finish_study(const StudyPlan& plan, PreparedStudy& p, bool interrupted) {
  const SummaryCounts c = write_summary(plan, p.layout, p.mine);
  p.folder->set_field("counts", {{"variants", c.variants}, {"complete", c.complete}, {"failed", c.failed}, {"interrupted", c.interrupted}, {"not_run", c.missing}});
  if (interrupted) {
    p.folder->interrupt();
    return 1;
  }
  if (c.complete == c.variants) {
    p.folder->complete();
    return 0;
  }
  p.folder->fail(fmt::format("{} of {} variants did not complete ({} failed, {} interrupted, {} not run)", c.variants - c.complete, c.variants,
                             c.failed, c.interrupted, c.missing));
  return 1;
}

int run_study(const fs::path& file, const StudyOptions& o) {
  const StudyPlan plan = checked_study(file, o.yes, o.tweaks);
  PreparedStudy p = prepare_study_folder(plan, o);
  if (!o.quiet)
    fmt::print("study {}: {} ({} of {} variants to run{})\n", plan.name, p.layout.dir.string(), p.to_run.size(), plan.variants.size(),
               o.shards > 1 ? fmt::format(", shard {}/{}", o.shard, o.shards) : "");
  run_local(plan, p.layout, p.to_run, o);
  const bool interrupted = o.stop && *o.stop;
  const int code = finish_study(plan, p, interrupted);
  if (!o.quiet) fmt::print("{}: {}/summary.md\n", interrupted ? "interrupted" : code == 0 ? "complete" : "failed", p.layout.dir.string());
  return code;
}

int merge_study(const fs::path& out, const std::vector<fs::path>& shards) {
  if (shards.empty()) throw InputError(SourceLoc{"study merge", 0, 0}, "", "no shard folders given");
  const auto first = read_json(shards.front() / "study.json");
  StudyTweaks tweaks;
  if (first.contains("command_line")) {
    for (const auto& s : first["command_line"].value("set", nlohmann::json::array())) tweaks.set.push_back(dsl::parse_override(s.get<std::string>()));
    tweaks.only = first["command_line"].value("variants", std::vector<int>{});
  }
  const StudyPlan plan = load_study(first.at("study_file").get<std::string>(), tweaks);
  if (plan.fingerprint != first.value("fingerprint", ""))
    throw InputError(fmt::format("the study file '{}' changed since the shards ran (fingerprint {} now, {} in the shards)",
                                 first.value("study_file", ""), plan.fingerprint, first.value("fingerprint", "")));
  PreparedStudy p;
  p.folder = std::make_unique<record::RunFolder>(record::RunFolder::create_exact(out));
  p.layout.dir = p.folder->dir();
  StudyOptions as_run;
  as_run.tweaks = tweaks;
  auto plan_j = plan_json(plan, as_run);
  plan_j["shard"] = "merged";
  for (auto& v : plan_j["variants"]) v.erase("in_this_folder");
  write_file_atomic(p.layout.dir / "study.json", plan_j.dump(2) + "\n");
  std::vector<std::string> sources;
  for (const auto& dir : shards) {
    const auto j = read_json(dir / "study.json");
    if (j.value("fingerprint", "") != plan.fingerprint)
      throw InputError(fmt::format("'{}' holds another study (fingerprint {}, not {})", dir.string(), j.value("fingerprint", "?"), plan.fingerprint));
    StudyLayout from{dir};
    for (const auto& jv : j.at("variants")) {
      if (!jv.value("in_this_folder", false)) continue;
      const auto& v = plan.variants.at(jv.at("index").get<std::size_t>());
      std::error_code ec;
      if (fs::exists(p.layout.variant_dir(v))) throw InputError(fmt::format("variant {} is in two shard folders (again in '{}')", v.id, dir.string()));
      fs::create_directories(p.layout.variant_dir(v).parent_path(), ec);
      fs::create_directories(p.layout.log_file(v).parent_path(), ec);
      if (fs::exists(from.variant_dir(v))) fs::copy(from.variant_dir(v), p.layout.variant_dir(v), fs::copy_options::recursive);
      for (const auto& [src, dst] : {std::pair{from.log_file(v), p.layout.log_file(v)}, std::pair{from.exit_file(v), p.layout.exit_file(v)}})
        if (fs::exists(src)) fs::copy_file(src, dst);
    }
    sources.push_back(dir.string());
  }
  p.folder->set_fields({{"task", "study"}, {"study_file", plan.file.string()}, {"fingerprint", plan.fingerprint}, {"shard", "merged"}, {"merged_from", sources}});
  for (const auto& v : plan.variants) p.mine.push_back(v.index);
  const int code = finish_study(plan, p, false);
  fmt::print("merged {} shard folder(s) into {}: {}\n", shards.size(), p.layout.dir.string(), code == 0 ? "complete" : "not every variant completed");
  return code;
}

}  // namespace blaberus::study
