// Colours as in the walking figures (desired vermillion, measured blue); the animal bluish green,
// the reference ROM reddish purple (far from the desired line's vermillion), a digitised animal
// history black. The animal's range is drawn over the ROM's where the two share an end.
#include "tasks/animal_range_figures.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace blaberus::tasks {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kBlue = 0, kRed = 1, kGreen = 2, kPurple = 4, kBlack = 6;

plot::Series series(std::string label, std::vector<double> x, std::vector<double> y, int colour, double width = 2.0) {
  plot::Series s;
  s.label = std::move(label);
  s.x = std::move(x);
  s.y = std::move(y);
  s.colour = colour;
  s.width = width;
  return s;
}

// A range's two ends as horizontal lines over [t0, t1], one series (a NaN breaks the line).
plot::Series range_lines(std::string label, const analysis::AngleRange& r, double t0, double t1, int colour) {
  return series(std::move(label), {t0, t1, kNaN, t0, t1}, {r.min, r.min, kNaN, r.max, r.max}, colour, 3.0);
}

bool known(const analysis::AngleRange& r) { return std::isfinite(r.min) && std::isfinite(r.max); }

}  // namespace

plot::Figure joint_range_figure(const JointRangeSeries& s, const analysis::AnimalRangeRow& row, const std::string& convention,
                                const RangeLabels& labels) {
  plot::Figure f;
  f.title = s.joint + ": robot against the animal's walking range";
  f.xlabel = "time [s]";
  f.ylabel = s.joint + " (" + convention + ") [deg]";
  const double t0 = s.t.empty() ? 0.0 : s.t.front(), t1 = s.t.empty() ? 1.0 : s.t.back();
  if (known(row.reference)) f.series.push_back(range_lines(labels.reference, row.reference, t0, t1, kPurple));
  if (known(row.animal)) f.series.push_back(range_lines(labels.animal, row.animal, t0, t1, kGreen));
  f.series.push_back(series("desired", s.t, s.q_des, kRed));
  f.series.push_back(series("measured", s.t, s.q, kBlue));
  if (!s.animal_t.empty()) f.series.push_back(series("animal (digitised)", s.animal_t, s.animal_q, kBlack));
  return f;
}

plot::Figure range_overview_figure(const std::vector<analysis::AnimalRangeRow>& rows, const std::string& convention,
                                   const std::string& title, const RangeLabels& labels) {
  plot::Figure f;
  f.title = title;
  f.xlabel = "joint angle (" + convention + ") [deg]";
  f.ylabel = "joint";
  // Joint k (top first) at y = n - k; its three bars just above, on and just below.
  plot::Series animal = series(labels.animal, {}, {}, kGreen, 6.0), reference = series(labels.reference, {}, {}, kPurple, 6.0),
               measured = series("measured", {}, {}, kBlue, 6.0);
  auto bar = [](plot::Series& s, const analysis::AngleRange& r, double y) {
    if (!known(r)) return;
    s.x.insert(s.x.end(), {r.min, r.max, kNaN});
    s.y.insert(s.y.end(), {y, y, kNaN});
  };
  const double n = static_cast<double>(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const double y = n - static_cast<double>(k);
    bar(animal, rows[k].animal, y + 0.25);
    bar(reference, rows[k].reference, y);
    bar(measured, rows[k].measured, y - 0.25);
    f.ytick_labels.emplace_back(y, rows[k].joint);
  }
  for (auto* s : {&animal, &reference, &measured})
    if (!s->x.empty()) f.series.push_back(std::move(*s));
  f.ylim = std::pair{0.4, n + 0.6};
  f.height_px = std::max(500, 120 + 55 * static_cast<int>(rows.size()));
  return f;
}

}  // namespace blaberus::tasks
