#include "record/report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace blaberus::record {
namespace {

void check_names(const std::vector<Metric>& metrics) {
  std::set<std::string, std::less<>> seen;
  for (const auto& m : metrics) {
    if (m.name.empty()) throw std::invalid_argument("a metric without a name");
    if (!seen.insert(m.name).second) throw std::invalid_argument("metric '" + m.name + "' given twice");
  }
}

// A table cell: '|' would end the cell and a newline the row.
std::string cell(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else if (c == '\n' || c == '\r') out += ' ';
    else out += c;
  }
  return out;
}

std::string format_value(double v) {
  if (std::isnan(v)) return "n/a";
  return fmt::format("{:.6g}", v);  // a report is read by people; metrics.json keeps every digit
}

}  // namespace

nlohmann::ordered_json metrics_json(const std::vector<Metric>& metrics) {
  check_names(metrics);
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& m : metrics) {
    nlohmann::ordered_json e;
    e["value"] = std::isnan(m.value) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(m.value);
    e["unit"] = m.unit;
    if (!m.seed.empty()) e["seed"] = m.seed;
    j[m.name] = std::move(e);
  }
  return j;
}

std::string render_report(const Report& report) {
  check_names(report.metrics);
  std::string md = "# " + cell(report.title.empty() ? "Run report" : report.title) + "\n\n";
  if (!report.summary.empty()) md += report.summary + "\n\n";

  if (!report.metrics.empty()) {
    const bool seed = std::any_of(report.metrics.begin(), report.metrics.end(),
                                  [](const Metric& m) { return !m.seed.empty(); });
    md += seed ? "| Metric | Value | Unit | Seed |\n|:--|--:|:--|:--|\n" : "| Metric | Value | Unit |\n|:--|--:|:--|\n";
    for (const auto& m : report.metrics) {
      md += fmt::format("| {} | {} | {} |", cell(m.name), format_value(m.value), cell(m.unit));
      if (seed) md += fmt::format(" {} |", cell(m.seed));
      md += "\n";
    }
    md += "\n";
  }

  if (!report.figures.empty()) {
    md += "## Figures\n\n";
    for (const auto& f : report.figures) {
      if (f.is_absolute())
        throw std::invalid_argument("report figure '" + f.string() + "' must be relative to the run folder");
      const std::string p = f.generic_string();
      // CommonMark needs <...> around a destination holding spaces or parentheses.
      const bool wrap = p.find_first_of(" ()") != std::string::npos;
      md += fmt::format("![{}]({}{}{})\n\n", f.stem().string(), wrap ? "<" : "", p, wrap ? ">" : "");
    }
  }
  return md;
}

}  // namespace blaberus::record
