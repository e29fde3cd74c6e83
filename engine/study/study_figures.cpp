#include "study/study_figures.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace blaberus::study {
namespace {

// A value as a short label: a file path by its name.
std::string short_value(const std::string& v) {
  const auto slash = v.find_last_of('/');
  return slash == std::string::npos ? v : v.substr(slash + 1);
}

std::string series_label(const Variant& v, const std::vector<std::string>& x_keys) {
  std::string label;
  for (const auto& s : v.settings) {
    if (std::find(x_keys.begin(), x_keys.end(), s.key) != x_keys.end()) continue;
    label += (label.empty() ? "" : ", ") + s.key.substr(s.key.rfind('.') + 1) + " = " + short_value(s.value);
  }
  return label;
}

// Numeric x: one line per combination of the other swept keys, against the first key's value.
plot::Figure numeric_figure(const StudyPlan& plan, const std::vector<SummaryRow>& rows, std::size_t m, std::vector<double>& failed_x) {
  plot::Figure f;
  f.legend_place = plot::Figure::LegendPlace::Inside;
  const std::string xkey = plan.swept_keys.front();
  // The unit the values are written in ("6 rad^-1" -> rad^-1), when they share one.
  std::string xunit = split_number_unit(rows.front().v->settings.front().value)->unit;
  for (const auto& r : rows)
    if (split_number_unit(r.v->settings.front().value)->unit != xunit) xunit.clear();
  f.xlabel = xunit.empty() ? xkey : xkey + " [" + xunit + "]";
  std::map<std::string, plot::Series> groups;
  for (const auto& r : rows) {
    const double x = split_number_unit(r.v->settings.front().value)->value;
    if (r.outcome.status != "complete") failed_x.push_back(x);
    if (r.outcome.status != "complete" || !r.values[m]) continue;
    const std::string label = series_label(*r.v, {xkey});
    auto& s = groups[label];
    s.label = label.empty() ? plan.metrics[m] : label;
    s.style = plot::Series::LinePoints;
    s.x.push_back(x);
    s.y.push_back(*r.values[m]);
  }
  for (auto& [label, s] : groups) f.series.push_back(std::move(s));
  return f;
}

// The position of `s` in `v`, appended when new (categories and series in order of appearance).
int index_of(std::vector<std::string>& v, const std::string& s) {
  const auto it = std::find(v.begin(), v.end(), s);
  if (it != v.end()) return static_cast<int>(it - v.begin());
  v.push_back(s);
  return static_cast<int>(v.size()) - 1;
}

// Categorical x: the combinations of the x keys' values side by side (named ticks), one marker
// series per combination of the other keys, nudged apart within a category so none hides another.
plot::Figure category_figure(const StudyPlan& plan, const std::vector<SummaryRow>& rows, std::size_t m, std::vector<double>& failed_x) {
  const std::vector<std::string> x_keys = plan.figure_x.empty() ? std::vector<std::string>{plan.swept_keys.front()} : plan.figure_x;
  std::vector<std::string> categories, series;
  std::vector<std::pair<int, int>> at;  // per row: category, series
  for (const auto& r : rows) {
    std::string cat;
    for (const auto& key : x_keys)
      for (const auto& s : r.v->settings)
        if (s.key == key) cat += (cat.empty() ? "" : ", ") + short_value(s.value);
    std::string ser;  // values only: the keys are said once, in the x label
    for (const auto& s : r.v->settings)
      if (std::find(x_keys.begin(), x_keys.end(), s.key) == x_keys.end()) ser += (ser.empty() ? "" : " / ") + short_value(s.value);
    at.emplace_back(index_of(categories, cat), index_of(series, ser));
  }
  plot::Figure f;
  f.width_px = 1500;  // room for the category names under the plot and the legend beside it
  std::string xlabel, series_keys;
  for (const auto& k : x_keys) xlabel += (xlabel.empty() ? "" : ", ") + k;
  for (const auto& k : plan.swept_keys)
    if (std::find(x_keys.begin(), x_keys.end(), k) == x_keys.end()) series_keys += (series_keys.empty() ? "" : " / ") + k.substr(k.rfind('.') + 1);
  f.xlabel = series_keys.empty() ? xlabel : xlabel + "   (markers: " + series_keys + ")";
  for (std::size_t c = 0; c < categories.size(); ++c) f.xtick_labels.emplace_back(static_cast<double>(c), categories[c]);
  f.xlim = std::make_pair(-0.5, static_cast<double>(categories.size()) - 0.5);
  const double n = static_cast<double>(series.size()), spread = std::min(0.15, 0.6 / n);
  std::vector<plot::Series> drawn(series.size());
  for (std::size_t s = 0; s < series.size(); ++s) {
    drawn[s].label = series[s].empty() ? plan.metrics[m] : series[s];
    drawn[s].style = plot::Series::Points;
    drawn[s].width = 3.0;
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto [c, s] = at[i];
    const double x = c + (s - 0.5 * (n - 1)) * spread;
    if (rows[i].outcome.status != "complete") failed_x.push_back(x);
    if (rows[i].outcome.status != "complete" || !rows[i].values[m]) continue;
    drawn[static_cast<std::size_t>(s)].x.push_back(x);
    drawn[static_cast<std::size_t>(s)].y.push_back(*rows[i].values[m]);
  }
  for (auto& s : drawn)
    if (!s.x.empty()) f.series.push_back(std::move(s));
  return f;
}

}  // namespace

plot::Figure metric_figure(const StudyPlan& plan, const std::vector<SummaryRow>& rows, std::size_t m, const std::string& unit) {
  bool numeric = plan.figure_x.empty();
  for (const auto& r : rows) numeric = numeric && split_number_unit(r.v->settings.front().value).has_value();
  std::vector<double> failed_x;
  plot::Figure f = numeric ? numeric_figure(plan, rows, m, failed_x) : category_figure(plan, rows, m, failed_x);
  f.title = fmt::format("{} ({})", plan.metrics[m], plan.name);
  f.ylabel = unit.empty() ? plan.metrics[m] : fmt::format("{} [{}]", plan.metrics[m], unit);
  if (!failed_x.empty()) {
    // Failed variants sit on the lowest value drawn (or 0 when none completed), in black.
    double ymin = INFINITY;
    for (const auto& r : rows)
      if (r.values[m]) ymin = std::min(ymin, *r.values[m]);
    plot::Series failed{"failed", failed_x, std::vector<double>(failed_x.size(), std::isfinite(ymin) ? ymin : 0.0), plot::Series::Points, 6, 3.0};
    f.series.push_back(std::move(failed));
  }
  return f;
}

}  // namespace blaberus::study
