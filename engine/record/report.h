#pragma once
// The researcher-facing summary of a run: metrics.json (machine-readable) and report.md (a
// title, a table of key metrics optionally next to the seed document's values, and figures).
// Rendering is pure (strings in, string out); RunFolder writes the files.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace blaberus::record {

struct Metric {
  std::string name;  // "forward speed"
  double value = 0.0;
  std::string unit;  // "m/s"; "" for none
  std::string seed;  // the seed document's value to compare with, as text ("0.3 (Fig. 4.2)"); "" for none
  std::string why{};  // why the value is NaN ("n/a"): said beside it, never a bare n/a
};

// A table of its own in the report ("joint tracking error": joints as rows, legs as columns).
struct Table {
  std::string title;
  std::vector<std::string> header;             // first cell names the row labels
  std::vector<std::vector<std::string>> rows;  // as many cells as the header
  std::string note{};                          // a line under the table
};

struct Report {
  std::string title;
  std::string summary;                          // an optional paragraph under the title
  // What was run, listed under "Run": scenario file, overrides, backend, gait, commanded speed...
  std::vector<std::pair<std::string, std::string>> facts;
  std::vector<Metric> metrics;
  std::vector<Table> tables;                    // after the metrics
  std::vector<std::filesystem::path> figures;   // relative to the run folder: "figures/q.png"
};

// {"forward speed": {"value": 0.31, "unit": "m/s", "seed": "0.3"}, ...} in the given order
// ("seed" only where set; a NaN value becomes null, with "why" when given). Empty or duplicate names throw
// std::invalid_argument.
nlohmann::ordered_json metrics_json(const std::vector<Metric>& metrics);

// Markdown. The "Seed" column appears only when some metric has a seed value; a NaN value is
// "n/a" with its why in a numbered note under the table. A table row of the wrong width throws
// std::invalid_argument. Absolute figure
// paths throw std::invalid_argument: the report must stay valid when the run folder moves.
std::string render_report(const Report& report);

}  // namespace blaberus::record
