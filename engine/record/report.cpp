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
    if (std::isnan(m.value) && !m.why.empty()) e["why"] = m.why;
    j[m.name] = std::move(e);
  }
  return j;
}

std::string render_report(const Report& report) {
  check_names(report.metrics);
  std::string md = "# " + cell(report.title.empty() ? "Run report" : report.title) + "\n\n";
  if (!report.summary.empty()) md += report.summary + "\n\n";

  if (!report.facts.empty()) {
    md += "## Run\n\n";
    for (const auto& [what, value] : report.facts) md += fmt::format("- {}: {}\n", what, value);
    md += "\n";
  }

  if (!report.metrics.empty()) {
    const bool seed = std::any_of(report.metrics.begin(), report.metrics.end(),
                                  [](const Metric& m) { return !m.seed.empty(); });
    md += seed ? "| Metric | Value | Unit | Seed |\n|:--|--:|:--|:--|\n" : "| Metric | Value | Unit |\n|:--|--:|:--|\n";
    // Reasons are numbered once each: six legs with the same reason share one note.
    std::vector<std::string> whys;
    for (const auto& m : report.metrics) {
      std::string value = format_value(m.value);
      if (std::isnan(m.value) && !m.why.empty()) {
        auto it = std::find(whys.begin(), whys.end(), m.why);
        if (it == whys.end()) it = whys.insert(whys.end(), m.why);
        value += fmt::format(" [{}]", it - whys.begin() + 1);
      }
      md += fmt::format("| {} | {} | {} |", cell(m.name), value, cell(m.unit));
      if (seed) md += fmt::format(" {} |", cell(m.seed));
      md += "\n";
    }
    md += "\n";
    for (std::size_t i = 0; i < whys.size(); ++i) md += fmt::format("[{}] n/a: {}\n", i + 1, cell(whys[i]));
    if (!whys.empty()) md += "\n";
  }

  for (const auto& t : report.tables) {
    if (!t.title.empty()) md += "### " + cell(t.title) + "\n\n";
    md += "|";
    for (const auto& h : t.header) md += " " + cell(h) + " |";
    md += "\n|";
    for (std::size_t c = 0; c < t.header.size(); ++c) md += c == 0 ? ":--|" : "--:|";
    md += "\n";
    for (const auto& row : t.rows) {
      if (row.size() != t.header.size())
        throw std::invalid_argument(fmt::format("table '{}': a row of {} cells under {} headings", t.title, row.size(), t.header.size()));
      md += "|";
      for (const auto& c : row) md += " " + cell(c) + " |";
      md += "\n";
    }
    md += "\n";
    if (!t.note.empty()) md += t.note + "\n\n";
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
