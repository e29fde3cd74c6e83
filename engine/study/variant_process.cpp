#include "study/variant_process.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/errors.h"
#include "html/study_report_html.h"

extern char** environ;

namespace blaberus::study {
namespace fs = std::filesystem;

fs::path self_executable() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw RunError("cannot find the running executable (/proc/self/exe): " + ec.message());
  return p;
}

std::vector<std::string> variant_command(const StudyPlan& plan, const Variant& v, const StudyLayout& layout) {
  // The variants' report.html pages share the study folder's copy of the replay script.
  std::vector<std::string> argv{self_executable().string(), "run", plan.base.string(), "--out", layout.variant_dir(v).string(), "--quiet",
                                "--replay-script", html::kVariantScript};
  for (const auto& o : overrides_of(plan, v)) {
    argv.push_back("--set");
    argv.push_back(o.path + "=" + o.value);
  }
  return argv;
}

pid_t start_variant(const StudyPlan& plan, const Variant& v, const StudyLayout& layout) {
  std::error_code ec;
  fs::remove_all(layout.variant_dir(v), ec);
  fs::remove(layout.exit_file(v), ec);
  fs::create_directories(layout.variant_dir(v).parent_path(), ec);
  fs::create_directories(layout.log_file(v).parent_path(), ec);
  const auto args = variant_command(plan, v, layout);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  const std::string log = layout.log_file(v).string();
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw RunError(fmt::format("cannot start variant {}: {}", v.id, std::strerror(rc)));
  return pid;
}

void write_exit_code(const StudyLayout& layout, const Variant& v, int exit_code) {
  write_file_atomic(layout.exit_file(v), std::to_string(exit_code) + "\n");
}

VariantOutcome read_outcome(const StudyLayout& layout, const Variant& v) {
  VariantOutcome o;
  int exit_code = -1;
  if (std::ifstream ef(layout.exit_file(v)); ef) ef >> exit_code;
  o.exit_code = exit_code;
  std::ifstream in(layout.variant_dir(v) / "manifest.json");
  if (in) {
    try {
      const auto m = nlohmann::json::parse(in);
      o.status = m.value("status", "missing");
      if (m.contains("error") && m["error"].is_string()) o.message = m["error"].get<std::string>();
      if (m.contains("timing") && m["timing"].is_object())
        for (const auto& [phase, seconds] : m["timing"].items())
          if (seconds.is_number()) o.timing[phase] = seconds.get<double>();
    } catch (const std::exception& e) {
      o.status = "failed";
      o.message = std::string("unreadable manifest: ") + e.what();
    }
  }
  // A process that died before or while writing its manifest: its exit status says so. SIGTERM
  // and SIGINT are how a study stops its variants: interrupted, not failed.
  const bool stopped = exit_code == 128 + SIGTERM || exit_code == 128 + SIGINT;
  if (exit_code > 0 && o.status != "failed" && o.status != "interrupted") o.status = stopped ? "interrupted" : "failed";
  if (exit_code == 0 && o.status != "complete") {
    o.status = "failed";
    o.message = "exited 0 without a complete manifest";
  }
  if (o.message.empty() && o.status != "complete") {
    std::ifstream logf(layout.log_file(v));
    std::string line, last;
    while (std::getline(logf, line))
      if (!line.empty()) last = line;
    o.message = last.empty() ? (exit_code >= 0 ? fmt::format("exit status {}", exit_code) : "") : last;
  }
  return o;
}

int exit_code_of(int wait_status) {
  if (WIFEXITED(wait_status)) return WEXITSTATUS(wait_status);
  if (WIFSIGNALED(wait_status)) return 128 + WTERMSIG(wait_status);
  return 1;
}

}  // namespace blaberus::study
