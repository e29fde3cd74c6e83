#include "tasks/footfall_figure.h"

#include <cmath>

namespace blaberus::tasks {
namespace {

plot::Series bars(const TimeSpans& spans, double row, double width, int colour, std::string label) {
  plot::Series s;
  s.label = std::move(label);
  s.width = width;
  s.colour = colour;
  for (const auto& [from, to] : spans) {
    s.x.insert(s.x.end(), {from, to, std::nan("")});
    s.y.insert(s.y.end(), {row, row, std::nan("")});
  }
  return s;
}

}  // namespace

plot::Figure footfall_figure(const std::vector<std::string>& legs, const std::vector<TimeSpans>& swing,
                             const std::vector<TimeSpans>& off_ground) {
  const int n = static_cast<int>(legs.size());
  plot::Figure f;
  // Rows named by leg, top to bottom, as the seed's figures 33 and 37 do; the names make a
  // legend of the same colours redundant.
  f.title = off_ground.empty() ? "Footfall pattern: bars are swing" : "Footfall: thick bars = commanded swing, thin = foot off the ground";
  f.xlabel = "time [s]";
  f.ylabel = "leg";
  f.ylim = std::pair{0.3, n + 0.7};
  f.legend = false;
  for (int l = 0; l < n; ++l) f.ytick_labels.emplace_back(n - l, legs[static_cast<std::size_t>(l)]);
  f.height_px = 500;
  for (int l = 0; l < n; ++l) {
    const auto i = static_cast<std::size_t>(l);
    f.series.push_back(bars(i < swing.size() ? swing[i] : TimeSpans{}, n - l, 8, l, legs[i]));
    if (i < off_ground.size()) f.series.push_back(bars(off_ground[i], n - l - 0.25, 3, l, ""));
  }
  return f;
}

TimeSpans spans_where_zero(const std::vector<double>& t, const std::vector<char>& flag) {
  TimeSpans out;
  if (t.size() != flag.size()) return out;
  for (std::size_t i = 0; i < t.size();) {
    if (flag[i]) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < t.size() && !flag[j]) ++j;
    out.emplace_back(t[i], t[j < t.size() ? j : t.size() - 1]);
    i = j;
  }
  return out;
}

}  // namespace blaberus::tasks
