#pragma once
// From a scenario file to one resolved document tree: `extends` files deep-merged underneath,
// `robot:` file references merged in, `--set key.path=value` overrides applied, and ${...}
// references and arithmetic evaluated against the nearest enclosing `params:` block.
#include <filesystem>
#include <string>
#include <vector>

#include "dsl/tree.h"

namespace blaberus::dsl {

struct Override {
  std::string path;   // "robot.legs.front.coxa_inclination"
  std::string value;  // YAML text: "0deg", "[1 in, 2 in]", "tripod"
  SourceLoc origin{}; // where the value was written (a study file); line 0: the command line
};

// Parses "key.path=value" as given to --set. Throws InputError on a malformed argument.
Override parse_override(const std::string& arg);

// Loads and resolves `file`. All problems are InputError with file:line:col.
Node load_resolved(const std::filesystem::path& file, const std::vector<Override>& overrides = {});

// Only the extends/robot merge of one file (no overrides, no params): used by tests and resolve.
Node load_merged(const std::filesystem::path& file);

// Evaluates ${...} and arithmetic in place. Exposed for tests.
void evaluate_params(Node& root);

}  // namespace blaberus::dsl
