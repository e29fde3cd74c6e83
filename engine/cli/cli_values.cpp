#include "cli/cli_values.h"

#include <filesystem>

#include "common/version.h"

#include "dsl/scenario.h"

namespace blaberus::cli {

std::string shipped_file(const std::string& relative) { return (std::filesystem::path(kSourceRoot) / relative).string(); }

std::string shipped_robot_file() { return shipped_file("scenarios/robots/robot5.yaml"); }

RobotArgsLoaded load_robot_args(const std::string& file, const std::vector<std::string>& sets, const std::string& rom,
                                const std::string& rom_key) {
  std::vector<dsl::Override> overrides;
  for (const auto& s : sets) overrides.push_back(dsl::parse_override(s));
  RobotArgsLoaded r;
  r.cfg = dsl::load_robot(file, overrides, &r.sources);
  r.model = model::compile_model(r.cfg, rom, &r.sources, rom.empty() ? "" : rom_key);
  return r;
}

}  // namespace blaberus::cli
