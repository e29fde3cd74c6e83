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
};

struct Report {
  std::string title;
  std::string summary;                          // an optional paragraph under the title
  std::vector<Metric> metrics;
  std::vector<std::filesystem::path> figures;   // relative to the run folder: "figures/q.png"
};

// {"forward speed": {"value": 0.31, "unit": "m/s", "seed": "0.3"}, ...} in the given order
// ("seed" only where set; a NaN value becomes null). Empty or duplicate names throw
// std::invalid_argument.
nlohmann::ordered_json metrics_json(const std::vector<Metric>& metrics);

// Markdown. The "Seed" column appears only when some metric has a seed value. Absolute figure
// paths throw std::invalid_argument: the report must stay valid when the run folder moves.
std::string render_report(const Report& report);

}  // namespace blaberus::record
