#include "record/signal_name.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <tuple>
#include <vector>

#include "common/text.h"

namespace blaberus::record {
namespace {

constexpr std::size_t kMaxUnitLength = 16;

bool is_name_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
}

std::vector<std::string_view> parts_of(std::string_view s) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = s.find('.', start);
    parts.push_back(s.substr(start, dot == std::string_view::npos ? dot : dot - start));
    if (dot == std::string_view::npos) return parts;
    start = dot + 1;
  }
}

// Shared by names and patterns: `allow_star` admits '*' inside parts.
std::string path_problem(std::string_view s, bool allow_star) {
  if (s.empty()) return "is empty";
  const auto parts = parts_of(s);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (parts[i].empty()) return "has an empty part (two dots, or a dot at an end)";
    for (char c : parts[i]) {
      if (is_name_char(c) || (allow_star && c == '*')) continue;
      return fmt::format("has the character '{}' in part '{}'; parts use only A-Z a-z 0-9 _{}", c,
                         parts[i], allow_star ? " and *" : "");
    }
    // "a**b" would read as "** across parts" glued to text; only a whole part may cross dots.
    if (allow_star && parts[i] != "**" && parts[i].find("**") != std::string_view::npos)
      return fmt::format("has '**' inside the part '{}'; '**' must be a whole part", parts[i]);
  }
  return {};
}

// Classic single-part wildcard match with backtracking to the last '*'.
bool part_match(std::string_view p, std::string_view s) {
  std::size_t pi = 0, si = 0, star = std::string_view::npos, resume = 0;
  while (si < s.size()) {
    if (pi < p.size() && p[pi] == '*') {
      star = pi++;
      resume = si;
    } else if (pi < p.size() && p[pi] == s[si]) {
      ++pi;
      ++si;
    } else if (star != std::string_view::npos) {
      pi = star + 1;
      si = ++resume;
    } else {
      return false;
    }
  }
  while (pi < p.size() && p[pi] == '*') ++pi;
  return pi == p.size();
}

bool parts_match(const std::vector<std::string_view>& p, std::size_t pi,
                 const std::vector<std::string_view>& n, std::size_t ni) {
  if (pi == p.size()) return ni == n.size();
  if (p[pi] == "**") {
    while (pi + 1 < p.size() && p[pi + 1] == "**") ++pi;  // "**.**" is "**"
    for (std::size_t k = ni; k <= n.size(); ++k)
      if (parts_match(p, pi + 1, n, k)) return true;
    return false;
  }
  return ni < n.size() && part_match(p[pi], n[ni]) && parts_match(p, pi + 1, n, ni + 1);
}

}  // namespace

std::string signal_name_problem(std::string_view name) { return path_problem(name, false); }

std::string signal_pattern_problem(std::string_view pattern) { return path_problem(pattern, true); }

std::string unit_problem(std::string_view unit) {
  if (unit.empty()) return "is empty (use \"1\" for a dimensionless signal)";
  if (unit.size() > kMaxUnitLength)
    return fmt::format("is {} characters long; units are at most {}", unit.size(), kMaxUnitLength);
  for (char c : unit) {
    const bool printable = c > ' ' && c < 0x7f;
    if (!printable || c == ',' || c == '[' || c == ']' || c == '"')
      return "may hold only printable ASCII without spaces, commas, brackets or quotes";
  }
  return {};
}

bool glob_match(std::string_view pattern, std::string_view name) {
  if (!signal_pattern_problem(pattern).empty()) return false;
  return parts_match(parts_of(pattern), 0, parts_of(name), 0);
}

std::vector<std::string> near_patterns(std::string_view pattern, const std::vector<std::string>& names, std::size_t limit) {
  if (!signal_pattern_problem(pattern).empty()) return {};
  const auto want = parts_of(pattern);
  // A pattern with '**' has no part-by-part correspondence; compare it as a whole name.
  const bool crossing = std::find(want.begin(), want.end(), "**") != want.end();
  std::size_t budget = 0;
  for (auto p : want) budget += p.size();
  budget = std::max<std::size_t>(2, budget / 3);
  // One wrong part is a likely slip whatever its spelling (leg.RF.*.q for joint.RF.*.q);
  // several wrong parts only when they are spelled close. Keyed by the part that was replaced
  // (-1: several), so three coordinates of one part do not crowd out a different part.
  struct Candidate {
    int wrong;  // parts replaced: fewer first
    std::size_t cost;
    int part;
    std::string text;
  };
  std::map<std::string, Candidate> found;
  for (const auto& name : names) {
    Candidate c{1, 0, -1, {}};
    if (crossing) {
      c.text = name;
      c.cost = edit_distance(pattern, name);
      if (c.cost > budget) continue;
    } else {
      const auto have = parts_of(name);
      if (have.size() != want.size()) continue;
      int wrong = 0;
      for (std::size_t i = 0; i < want.size(); ++i) {
        const bool fits = part_match(want[i], have[i]);
        if (!fits) {
          c.cost += edit_distance(want[i], have[i]);
          c.part = wrong++ == 0 ? static_cast<int>(i) : -1;
        }
        c.text += (i ? "." : "") + std::string(fits ? want[i] : have[i]);
      }
      if (wrong == 0 || (wrong > 1 && c.cost > budget)) continue;
      c.wrong = wrong;
    }
    auto [it, added] = found.emplace(c.text, c);
    if (!added && c.cost < it->second.cost) it->second = c;
  }
  std::vector<Candidate> ranked;
  for (const auto& [text, c] : found) ranked.push_back(c);
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const Candidate& a, const Candidate& b) { return std::tie(a.wrong, a.cost) < std::tie(b.wrong, b.cost); });
  std::vector<std::string> out;
  std::map<int, int> per_part;
  for (const auto& c : ranked) {
    if (out.size() == limit) break;
    if (++per_part[c.part] > 2) continue;
    out.push_back(c.text);
  }
  return out;
}

}  // namespace blaberus::record
