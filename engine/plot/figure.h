#pragma once
// Figures for reports and papers: line and scatter plots on PLplot's cairo devices, styled
// for print (white background, dark grey axes, a light grid, a colour-blind-safe palette)
// and written atomically as PNG, SVG and/or PDF.
//
// Text is drawn literally (a '#' is not a PLplot escape) and may be any UTF-8: use "m/s²",
// "θ (rad)", "µm" for units. Sizes are in pixels for PNG and in points (1/72 in) for SVG and
// PDF, so all three formats share one layout.
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace blaberus::plot {

// The series colours, in order (Okabe & Ito, "Color Universal Design", 2008): blue,
// vermillion, bluish green, orange, reddish purple, sky blue, black, yellow.
inline constexpr int kPaletteSize = 8;

struct Series {
  enum Style { Line, Points, LinePoints };
  std::string label;         // legend text; an empty label keeps the series out of the legend
  std::vector<double> x, y;  // equal lengths; NaN/inf points are skipped (a line breaks there)
  Style style = Line;
  int colour = -1;     // palette index (taken modulo kPaletteSize); -1: by position
  double width = 2.0;  // line width in px; markers are sized from it
};

struct Figure {
  std::string title, xlabel, ylabel;  // units in the labels are the caller's job
  std::vector<Series> series;
  bool equal_aspect = false;  // one data unit is as long on x as on y (paths, maps)
  std::optional<std::pair<double, double>> xlim, ylim;  // low < high; default: data + 3%
  bool legend = true;
  // Outside: right of the plot area, top-aligned, so it never covers data (the default).
  // Inside: in the corner of the plot area that hides the least data.
  enum class LegendPlace { Outside, Inside };
  LegendPlace legend_place = LegendPlace::Outside;
  // Named y ticks instead of numbers (rows of a footfall diagram: {6, "RF"}, ..., {1, "LR"}).
  std::vector<std::pair<double, std::string>> ytick_labels;
  // Named x ticks (categories of a study: {0, "tripod, flat"}, {1, "tripod, step"}, ...).
  std::vector<std::pair<double, std::string>> xtick_labels;
  int width_px = 1000, height_px = 750;
  double font_scale = 1.0;  // text size relative to the default for this size
};

// Panels stacked top to bottom on one page, e.g. x, y and z error against time. Each
// panel's width_px, height_px and font_scale are ignored in favour of the page's. When every
// panel's legend lists the same labels, the page shows that legend once, beside the first panel.
struct MultiFigure {
  std::string title;  // over the whole page
  std::vector<Figure> panels;
  bool share_x = false;  // one x range for all; x numbers and label only under the last panel
  int width_px = 1000;
  int height_px = 0;  // 0: 300 px per panel, plus room for the title
  double font_scale = 1.0;
};

struct Formats {
  bool png = true, svg = false, pdf = false;
};

// Writes stem.png / stem.svg / stem.pdf (the extension is appended, never replaced), each
// via "<file>.partial" renamed once complete and checked; no format selected writes nothing
// (the figure is still validated). SVG files carry the title and
// labels as <title>/<desc> (cairo draws the text itself as outlines).
// Throws InputError for a malformed figure (x/y lengths differ, limits not finite or not
// low < high, size out of 50..10000 px) and RunError when the output cannot be written or
// PLplot fails (including a missing cairo driver). Thread-safe: plotting is serialised.
void save_figure(const Figure& figure, const std::filesystem::path& stem, Formats formats = {});
void save_figure(const MultiFigure& figure, const std::filesystem::path& stem,
                 Formats formats = {});

}  // namespace blaberus::plot
