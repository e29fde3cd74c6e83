#pragma once
// Small text helpers shared by the scenario language and the CLI.
#include <string>
#include <string_view>
#include <vector>

namespace blaberus {

// Edit distance, for "did you mean ..." suggestions.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `word`, or "" when none is close enough to be a likely typo.
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);

std::vector<std::string> split(std::string_view s, char sep);
std::string trim(std::string_view s);

}  // namespace blaberus
