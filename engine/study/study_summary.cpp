#include "study/study_summary.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "common/atomic_file.h"
#include "common/errors.h"
#include "html/study_report_html.h"
#include "plot/figure.h"
#include "study/study_figures.h"
#include "render/image.h"

namespace blaberus::study {
namespace fs = std::filesystem;
namespace {

using Row = SummaryRow;

nlohmann::json read_metrics(const fs::path& dir) {
  std::ifstream in(dir / "metrics.json");
  if (!in) return nlohmann::json::object();
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception&) {
    return nlohmann::json::object();
  }
}

// "## Cost per variant": the medians of the complete variants' manifest `timing` (wall seconds),
// what a study's variant costs in setup (scenario, model, IK networks, meshes, precharge) against
// its stepping and its analysis and figures.
std::string cost_section(const std::vector<SummaryRow>& rows) {
  static const std::array<std::pair<const char*, const char*>, 5> kPhases{{{"load_s", "load (scenario, model)"},
                                                                           {"setup_s", "setup (gait plan, IK, plant, precharge)"},
                                                                           {"stepping_s", "stepping"},
                                                                           {"analysis_s", "analysis, figures, report"},
                                                                           {"report_html_s", "report.html"}}};
  std::vector<std::vector<double>> seconds(kPhases.size());
  std::vector<double> totals;
  for (const auto& r : rows) {
    if (r.outcome.status != "complete" || r.outcome.timing.empty()) continue;
    double total = 0;
    for (std::size_t p = 0; p < kPhases.size(); ++p)
      if (const auto it = r.outcome.timing.find(kPhases[p].first); it != r.outcome.timing.end()) {
        seconds[p].push_back(it->second);
        total += it->second;
      }
    totals.push_back(total);
  }
  if (totals.empty()) return "";
  const auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  };
  const double total = median(totals);
  std::string md = fmt::format("\n## Cost per variant\n\nWall seconds, median of {} complete variant(s) (each variant's manifest `timing`):\n\n"
                               "| phase | seconds | share |\n|:--|--:|--:|\n", totals.size());
  for (std::size_t p = 0; p < kPhases.size(); ++p)
    if (!seconds[p].empty()) {
      const double t = median(seconds[p]);
      md += fmt::format("| {} | {:.2f} | {:.0f} % |\n", kPhases[p].second, t, total > 0 ? 100 * t / total : 0.0);
    }
  md += fmt::format("| total | {:.2f} | |\n", total);
  return md;
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return q + "\"";
}

std::string md_cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c == '\n' ? ' ' : c);
  return out;
}

std::string safe_name(const std::string& s) {
  std::string o;
  for (char c : s) o += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return o;
}

void write_figures(const StudyPlan& plan, const StudyLayout& layout, const std::vector<Row>& rows, const std::vector<std::string>& units) {
  if (plan.swept_keys.empty() || plan.metrics.empty() || rows.empty()) return;
  std::error_code ec;
  fs::create_directories(layout.dir / "figures", ec);
  for (std::size_t m = 0; m < plan.metrics.size(); ++m)
    plot::save_figure(metric_figure(plan, rows, m, units[m]), layout.dir / "figures" / safe_name(plan.metrics[m]));
}

void write_contact_sheet(const StudyPlan& plan, const StudyLayout& layout, const std::vector<Row>& rows) {
  std::vector<render::Image> cells;
  std::vector<std::string> captions;
  for (const auto& r : rows) {
    const fs::path snaps = layout.variant_dir(*r.v) / "snapshots";
    std::error_code ec;
    if (!fs::is_directory(snaps, ec)) continue;
    std::vector<fs::path> pngs;
    for (const auto& e : fs::directory_iterator(snaps, ec))  // frames, not the run's own sheets
      if (e.path().extension() == ".png" && e.path().filename().string().rfind("contact_sheet", 0) != 0) pngs.push_back(e.path());
    if (pngs.empty()) continue;
    std::sort(pngs.begin(), pngs.end());
    cells.push_back(render::fit_into(render::read_png(pngs.front()), 320, 240));
    // One line under a 320 px cell: a path shows its file name, and the line stops at what fits.
    std::string caption = fmt::format("{}:", r.v->index);
    for (const auto& s : r.v->settings) {
      const auto slash = s.value.find_last_of('/');
      caption += " " + (slash == std::string::npos ? s.value : s.value.substr(slash + 1));
    }
    constexpr std::size_t kCaptionChars = 44;
    if (caption.size() > kCaptionChars) caption = caption.substr(0, kCaptionChars - 3) + "...";
    captions.push_back(caption);
  }
  if (cells.empty()) return;
  (void)plan;
  render::write_png(render::contact_sheet(cells, captions, std::min<int>(4, static_cast<int>(cells.size()))), layout.dir / "contact_sheet.png");
}

}  // namespace

SummaryCounts write_summary(const StudyPlan& plan, const StudyLayout& layout, const std::vector<int>& indices) {
  std::vector<Row> rows;
  std::vector<std::string> units(plan.metrics.size());
  SummaryCounts counts;
  for (const int i : indices) {
    Row r;
    r.v = &plan.variants.at(static_cast<std::size_t>(i));
    r.outcome = read_outcome(layout, *r.v);
    // Messages name the variant's folder; inside the summary it is relative to the study.
    for (std::string::size_type p; (p = r.outcome.message.find(layout.dir.string())) != std::string::npos;)
      r.outcome.message.replace(p, layout.dir.string().size(), ".");
    const auto metrics = r.outcome.status == "complete" ? read_metrics(layout.variant_dir(*r.v)) : nlohmann::json::object();
    for (std::size_t m = 0; m < plan.metrics.size(); ++m) {
      const auto it = metrics.find(plan.metrics[m]);
      if (it != metrics.end() && it->is_object() && (*it)["value"].is_number()) {
        r.values.push_back((*it)["value"].get<double>());
        if (units[m].empty() && (*it)["unit"].is_string()) units[m] = (*it)["unit"].get<std::string>();
      } else {
        r.values.push_back(std::nullopt);
      }
    }
    ++counts.variants;
    const auto& st = r.outcome.status;
    (st == "complete" ? counts.complete : st == "failed" ? counts.failed : st == "interrupted" ? counts.interrupted : counts.missing)++;
    rows.push_back(std::move(r));
  }

  std::string csv = "variant,id";
  for (const auto& k : plan.swept_keys) csv += "," + csv_cell(k);
  csv += ",status,exit_status";
  for (std::size_t m = 0; m < plan.metrics.size(); ++m) csv += "," + csv_cell(units[m].empty() ? plan.metrics[m] : plan.metrics[m] + " [" + units[m] + "]");
  csv += ",message\n";
  std::string md = fmt::format("# Study {}\n\n{}{}Base scenario `{}`; {} variant(s): {} complete, {} failed, {} interrupted, {} not run.\n\n",
                               plan.name, plan.description, plan.description.empty() ? "" : "\n\n", plan.base.filename().string(),
                               counts.variants, counts.complete, counts.failed, counts.interrupted, counts.missing);
  md += "| variant | id |";
  for (const auto& k : plan.swept_keys) md += " " + md_cell(k) + " |";
  md += " status |";
  for (std::size_t m = 0; m < plan.metrics.size(); ++m) md += " " + md_cell(plan.metrics[m]) + (units[m].empty() ? "" : " [" + units[m] + "]") + " |";
  md += "\n|--:|:--|";
  for (std::size_t k = 0; k < plan.swept_keys.size(); ++k) md += "--:|";
  md += ":--|";
  for (std::size_t m = 0; m < plan.metrics.size(); ++m) md += "--:|";
  md += "\n";
  std::vector<std::string> notes;
  for (const auto& r : rows) {
    csv += fmt::format("{},{}", r.v->index, r.v->id);
    md += fmt::format("| {} | `{}` |", r.v->index, r.v->id);
    for (const auto& s : r.v->settings) {
      csv += "," + csv_cell(s.value);
      md += " " + md_cell(s.value) + " |";
    }
    csv += "," + r.outcome.status + "," + (r.outcome.exit_code >= 0 ? std::to_string(r.outcome.exit_code) : "");
    md += " " + r.outcome.status + " |";
    for (const auto& val : r.values) {
      csv += "," + (val ? fmt::format("{:.17g}", *val) : "");
      md += " " + (val ? fmt::format("{:.4g}", *val) : "") + " |";
    }
    csv += "," + csv_cell(r.outcome.message) + "\n";
    md += "\n";
    if (r.outcome.status != "complete") notes.push_back(fmt::format("- variant {} `{}` {}: {}", r.v->index, r.v->id, r.outcome.status, r.outcome.message));
  }
  for (std::size_t m = 0; m < plan.metrics.size(); ++m) {
    bool any = false;
    for (const auto& r : rows) any = any || r.values[m].has_value();
    if (!any && counts.complete > 0) notes.push_back(fmt::format("- no complete variant reports a metric named '{}' (see a variant's metrics.json)", plan.metrics[m]));
  }
  if (!notes.empty()) {
    md += "\n";
    for (const auto& n : notes) md += n + "\n";
  }
  md += cost_section(rows);
  write_file_atomic(layout.dir / "summary.csv", csv);
  write_figures(plan, layout, rows, units);
  write_contact_sheet(plan, layout, rows);
  if (!plan.swept_keys.empty() && !plan.metrics.empty()) {
    md += "\n## Figures\n\n";
    for (const auto& m : plan.metrics) md += fmt::format("![{}](figures/{}.png)\n", m, safe_name(m));
  }
  if (fs::exists(layout.dir / "contact_sheet.png")) md += "\n![variants](contact_sheet.png)\n";
  write_file_atomic(layout.dir / "summary.md", md);
  write_file_atomic(layout.dir / "report.md", md);  // what every output folder offers to read first
  // report.html: the same, and the variants that wrote a page, their replays side by side.
  std::vector<html::StudyVariantPage> pages;
  for (const auto& r : rows) {
    if (!fs::exists(layout.variant_dir(*r.v) / "report.html")) continue;
    std::string label;
    for (const auto& st : r.v->settings) label += (label.empty() ? "" : ", ") + st.key + "=" + st.value;
    pages.push_back({fmt::format("{} ({})", r.v->index, r.v->id.substr(0, 6)), label,
                     fs::relative(layout.variant_dir(*r.v) / "report.html", layout.dir).generic_string()});
  }
  html::write_study_report_html(layout.dir, md, pages);
  return counts;
}

}  // namespace blaberus::study
