#pragma once
// Shared helpers of the unit tests: the shipped Robot V model and running the built CLI.
#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "dsl/scenario.h"
#include "model/model.h"

namespace blaberus::test {

inline std::filesystem::path source_dir() { return BLABERUS_SOURCE_DIR; }
inline std::filesystem::path robot5_file() { return source_dir() / "scenarios/robots/robot5.yaml"; }

inline model::Model robot5(const std::string& rom = "", const std::vector<dsl::Override>& o = {}) {
  dsl::SourceMap sources;
  const auto cfg = dsl::load_robot(robot5_file(), o, &sources);
  return model::compile_model(cfg, rom, &sources);
}

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs the built `blaberus` with arguments (a shell string) from the repository root.
inline CommandResult run_cli(const std::string& args) {
  const std::string cmd = "cd '" + source_dir().string() + "' && '" + std::string(BLABERUS_CLI) + "' " + args + " 2>&1";
  CommandResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline std::filesystem::path fresh_temp_dir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("blaberus-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d;
}

}  // namespace blaberus::test
