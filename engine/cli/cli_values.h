#pragma once
// Values typed on the command line ("gamma=-30deg", "x=0in") read with the scenario language's
// own unit rules, so a missing or wrong unit gets the same message as in a file.
#include <string>
#include <vector>

#include "dsl/archive.h"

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

}  // namespace blaberus::cli
