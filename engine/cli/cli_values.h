#pragma once
// Values typed on the command line ("gamma=-30deg", "x=0in") read with the scenario language's
// own unit rules, so a missing or wrong unit gets the same message as in a file.
#include <string>
#include <vector>

#include "dsl/archive.h"
#include "dsl/robot_config.h"
#include "model/model.h"

namespace blaberus::cli {

// Reads `text` as a quantity of Q's dimension; appends any problem to `diags` (located at
// `loc`, named `name`) and returns false then.
template <class Q>
bool read_cli_quantity(const std::string& text, const SourceLoc& loc, const std::string& name, Q& out,
                       std::vector<Diagnostic>& diags) {
  dsl::Node n;
  n.kind = dsl::Node::Kind::Scalar;
  n.scalar = text;
  n.loc = loc;
  dsl::ParseContext ctx;
  dsl::read_value(n, out, name, ctx, {});
  diags.insert(diags.end(), ctx.diags.begin(), ctx.diags.end());
  return ctx.diags.empty();
}

// The shipped Robot V (scenarios/robots/robot5.yaml of this engine's source tree): the default of
// every --robot, so commands work from any directory.
std::string shipped_robot_file();
// A file of the engine's source tree by its path there ("scenarios/data/...").
std::string shipped_file(const std::string& relative);

// A robot file named on the command line, with its --set overrides, compiled with a ROM set
// ("" = its default; `rom_key` names the option for errors).
struct RobotArgsLoaded {
  dsl::RobotConfig cfg;
  dsl::SourceMap sources;
  model::Model model;
};
RobotArgsLoaded load_robot_args(const std::string& file, const std::vector<std::string>& sets, const std::string& rom = "",
                                const std::string& rom_key = "--rom");

}  // namespace blaberus::cli
