#include "cli/display_units.h"

#include <array>
#include <optional>
#include <utility>

#include "common/errors.h"
#include "dsl/units.h"

namespace blaberus::cli {
namespace {

// The recorded unit as a quantity of one of it; nullopt for units the language does not parse
// ("1" for flags, counts).
std::optional<dsl::Quantity> one_of(const std::string& unit) {
  if (unit.empty() || unit == "1") return std::nullopt;
  try {
    return dsl::parse_quantity("1 " + unit);
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

// The seed draws angles in degrees, lengths and speeds in inches, pressures in kPa or psi.
constexpr std::array kDefaults{std::pair{"rad", "deg"}, std::pair{"rad/s", "deg/s"}, std::pair{"m", "in"},
                               std::pair{"m/s", "in/s"}, std::pair{"Pa", "kPa"}};

}  // namespace

bool same_dimension(const std::string& unit, const std::string& recorded) {
  const auto a = one_of(unit), b = one_of(recorded);
  return a && b && a->dim == b->dim;
}

DisplayUnit display_unit(const std::string& recorded, const std::vector<std::string>& wanted) {
  for (const auto& w : wanted)
    if (!one_of(w))
      throw InputError(SourceLoc{"--unit", 0, 0}, "", "unknown unit '" + w + "'", "for example deg, rad, kPa, psi, in, mm");
  const auto rec = one_of(recorded);
  if (!rec) return {recorded, 1.0, ""};
  std::string target;
  for (const auto& w : wanted)
    if (same_dimension(w, recorded)) {
      target = w;
      break;
    }
  if (target.empty())
    for (const auto& [from, to] : kDefaults)
      if (recorded == from) target = to;
  if (target.empty()) target = recorded;
  return {target, rec->si / one_of(target)->si, dsl::dim_name(rec->dim)};
}

}  // namespace blaberus::cli
