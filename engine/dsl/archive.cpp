#include "dsl/archive.h"

#include "dsl/units.h"

namespace blaberus::dsl {

std::optional<Quantity> read_quantity(const Node& n, const std::string& path, ParseContext& ctx, const Dim& want,
                                      const FieldOpts& o) {
  if (!n.is_scalar()) {
    ctx.error(n.loc, path, "expected " + a_dim_name(want) + ", got " + n.kind_name());
    return std::nullopt;
  }
  Quantity q;
  try {
    q = parse_quantity(n.scalar);
  } catch (const std::invalid_argument& e) {
    ctx.error(n.loc, path, std::string(e.what()) + "; expected " + a_dim_name(want),
              want == dims::None ? std::string{} : "units for " + dim_name(want) + ": " + units_for(want));
    return std::nullopt;
  }
  if (!(q.dim == want)) {
    if (q.dim == dims::None)
      ctx.error(n.loc, path, "'" + n.scalar + "' has no unit; expected " + a_dim_name(want),
                "write it with a unit, one of: " + units_for(want));
    else
      ctx.error(n.loc, path, "'" + n.scalar + "' is " + a_dim_name(q.dim) + "; expected " + a_dim_name(want),
                "units for " + dim_name(want) + ": " + units_for(want));
    return std::nullopt;
  }
  auto bound = [&](const char* text) { return parse_quantity(text).si; };
  if (o.min && q.si < bound(o.min)) {
    ctx.error(n.loc, path, "value '" + n.scalar + "' is below the minimum " + o.min);
    return std::nullopt;
  }
  if (o.max && q.si > bound(o.max)) {
    ctx.error(n.loc, path, "value '" + n.scalar + "' is above the maximum " + o.max);
    return std::nullopt;
  }
  return q;
}

nlohmann::json quantity_schema(const Dim& d) {
  // Number, then a unit of the right kind; or an expression resolved before typing.
  std::string units;
  for (const auto& u : split(units_for(d), ','))
    units += (units.empty() ? "" : "|") + trim(u);
  for (char& c : units)
    if (c == '*' || c == '^') c = '.';  // keep the regex simple: '.' stands for '*' and '^'
  const std::string num = "^\\s*[-+]?(\\d+\\.?\\d*|\\.\\d+)([eE][-+]?\\d+)?";
  nlohmann::json alts = nlohmann::json::array();
  if (d == dims::None) {
    alts.push_back({{"type", "number"}});
    alts.push_back({{"type", "string"}, {"pattern", num + "\\s*%?\\s*$"}});
  } else {
    alts.push_back({{"type", "string"}, {"pattern", num + "\\s*(" + units + ")\\s*$"}});
  }
  alts.push_back({{"type", "string"}, {"pattern", "\\$\\{|^\\s*\\(|^\\s*[-+.0-9][^\\s]*.*\\s[-+*/]\\s"}});
  return {{"anyOf", alts}, {"x-unit-of", dim_name(d)}};
}

}  // namespace blaberus::dsl
