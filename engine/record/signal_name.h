#pragma once
// Signal names are hierarchical dot paths ("leg.RF.alpha.q") of [A-Za-z0-9_] parts. One set of
// rules serves the registry (names a controller registers), the readers (names found in a file)
// and glob patterns from the command line, so every name that can be registered can be selected.
#include <string>
#include <string_view>
#include <vector>

namespace blaberus::record {

// Each returns "" when the argument is valid, otherwise a sentence saying what is wrong.
std::string signal_name_problem(std::string_view name);
// A pattern is a dot path whose parts may hold '*' (any run inside one part) or be exactly "**"
// (zero or more whole parts): "leg.RF.*.q", "leg.**.q", "**".
std::string signal_pattern_problem(std::string_view pattern);
// Units are short printable ASCII without separators the CSV header uses: "rad", "m/s^2", "1".
std::string unit_problem(std::string_view unit);

// True when `name` matches `pattern` (see signal_pattern_problem). A malformed pattern matches
// nothing; callers that take patterns from users validate them first to say why.
bool glob_match(std::string_view pattern, std::string_view name);

// For a pattern that matches none of `names`: up to `limit` patterns close to it that match some
// ("leg.RF.*.q" -> "joint.RF.*.q"), each part that does not match replaced by the nearest name's
// part, closest first. Empty when nothing is near enough to be a likely slip.
std::vector<std::string> near_patterns(std::string_view pattern, const std::vector<std::string>& names, std::size_t limit = 3);

}  // namespace blaberus::record
