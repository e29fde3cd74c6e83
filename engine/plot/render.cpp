#include "plot/render.h"

#include <fmt/format.h>
#include <plstream.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "common/errors.h"
#include "plot/geometry.h"

namespace blaberus::plot::detail {
namespace {

// cmap0 slots. PLplot paints the page in slot 0; the rest are ours.
enum Slot : PLINT { kBackground, kAxis, kText, kGrid, kLegendEdge, kFirstSeries };
struct Rgb {
  PLINT r, g, b;
};
// clang-format off
constexpr std::array<Rgb, kFirstSeries + kPaletteSize> kColours = {{
    {255, 255, 255},  // background
    {77, 77, 77},     // frame, ticks, tick numbers
    {34, 34, 34},     // labels, titles, legend text
    {230, 230, 230},  // grid
    {204, 204, 204},  // legend frame
    // Okabe-Ito: distinguishable with every common colour-vision deficiency.
    {0, 114, 178}, {213, 94, 0}, {0, 158, 115}, {230, 159, 0},
    {204, 121, 167}, {86, 180, 233}, {0, 0, 0}, {240, 228, 66}}};
// clang-format on

constexpr double kMmPerPx = 25.4 / 72.0;  // the cairo devices work at 72 dpi
// Pango renders PLplot's character height at 96 dpi on the 72 dpi page: glyphs come out 4/3
// of the height asked for (measured on cap heights in the PNG).
constexpr double kEmPerChr = 4.0 / 3.0;
constexpr double kNumScale = 0.85;    // tick numbers, relative to body text
constexpr double kTitleScale = 1.15;  // titles
constexpr double kLegendScale = 0.9;
constexpr double kLegendInset = 0.6;  // em between the legend and the plot area's edge

// Sizes shared by everything on one page; lengths in mm.
struct Style {
  double px = kMmPerPx;  // one pixel
  double em = 1.0;       // body font size
  double axis_w_px = 1.0, grid_w_px = 1.0;
};

Style style_for(const Page& page) {
  Style st;
  // Text in proportion to the page (22 px on the default 1000 x 750) so that a figure
  // scaled to a column keeps readable text; never below 7 px.
  const double base = std::min(page.width_px, static_cast<int>(1.6 * page.height_px));
  const double em_px = std::max(7.0, page.font_scale * 0.022 * base);
  st.em = em_px * st.px;
  st.axis_w_px = std::max(0.75, em_px / 22.0);
  st.grid_w_px = 0.8 * st.axis_w_px;
  return st;
}

// PLplot treats '#' as an escape; "##" prints one. Other text passes as valid UTF-8.
std::string literal(std::string_view s) {
  std::string out;
  for (char c : valid_utf8(s)) out += c == '#' ? "##" : std::string(1, c);
  return out;
}

// Tick numbers use a true minus sign (U+2212), as typeset mathematics does.
std::string typeset(const std::string& number) {
  std::string out;
  for (char c : number) out += c == '-' ? "\xE2\x88\x92" : std::string(1, c);
  return out;
}

// Text `mm` outside the plot area's `side` (PLplot mtex sides: "b", "t", "l", "lv"), its
// vertical middle on that line, at character scale `scale`.
void edge_text(plstream& pl, const char* side, double mm, double pos, double just,
               const std::string& text, double scale, const Style& st) {
  const double ch = st.em * scale / kEmPerChr;
  pl.schr(0.0, scale);
  pl.mtex(side, mm / ch, pos, just, text.c_str());
  pl.schr(0.0, 1.0);
}

int series_key(const Series& s, std::size_t index) {
  return (s.colour >= 0 ? s.colour : static_cast<int>(index)) % kPaletteSize;
}

// A panel with its ranges, ticks and place on the page resolved.
struct Panel {
  const Figure* fig = nullptr;
  Range x, y;
  bool x_fixed = false, y_fixed = false;
  bool x_numbers = true;  // tick numbers and x label under this panel
  bool legend = false;    // this panel draws a legend (a shared one: the first panel only)
  Ticks xt, yt;
  double top = 0, bottom = 0;           // decorations above / below the plot area
  double x0 = 0, y0 = 0, w = 1, h = 1;  // plot area from the page's bottom left
};

int tick_target(double len_mm, double spacing_em, const Style& st) {
  return std::clamp(static_cast<int>(len_mm / (spacing_em * st.em)), 2, 10);
}

double widest(const Ticks& t, double em) {
  double w = 0.0;
  for (const auto& l : t.labels) w = std::max(w, text_width_em(typeset(l)) * em);
  return w;
}

std::string exponent_label(int e) { return "×10#u" + typeset(std::to_string(e)) + "#d"; }

constexpr double kPad = 0.03;  // data ranges get 3% of their span on each side

std::vector<std::string> legend_labels(const Figure& f) {
  std::vector<std::string> out;
  if (!f.legend) return out;
  for (const auto& s : f.series)
    if (!s.label.empty()) out.push_back(s.label);
  return out;
}

// Width and height of a figure's legend box in mm (0 x 0 without one).
std::pair<double, double> legend_size(const Figure& f, const Style& st) {
  const auto labels = legend_labels(f);
  if (labels.empty()) return {0.0, 0.0};
  const double em = st.em * kLegendScale;
  const double pad = 0.55 * em, row = 1.45 * em, sample = 2.2 * em, gap = 0.6 * em;
  double text_w = 0.0;
  for (const auto& l : labels) text_w = std::max(text_w, text_width_em(valid_utf8(l)) * em);
  return {2 * pad + sample + gap + text_w, 2 * pad + row * static_cast<double>(labels.size())};
}

// Numbered y ticks: the target count, raised until at least three fall inside the range (a
// nice step can leave only two on a short stacked panel).
Ticks y_ticks(const Range& r, int target) {
  Ticks t = make_ticks(r, target);
  for (int n = target + 1; t.at.size() < 3 && n <= 12; ++n) t = make_ticks(r, n);
  return t;
}

// Named ticks replace the numbers (footfall rows, categories); the grid keeps to them.
Ticks named_ticks(const std::vector<std::pair<double, std::string>>& named) {
  Ticks t;
  t.minor = 1;
  double step = 0.0;
  for (std::size_t i = 0; i < named.size(); ++i) {
    t.at.push_back(named[i].first);
    t.labels.push_back(named[i].second);
    if (i > 0) {
      const double d = std::abs(named[i].first - named[i - 1].first);
      if (d > 0 && (step == 0.0 || d < step)) step = d;
    }
  }
  t.step = step > 0 ? step : 1.0;
  return t;
}

Ticks x_ticks(const Panel& p, double length_mm, const Style& st) {
  return p.fig->xtick_labels.empty() ? make_ticks(p.x, tick_target(length_mm, 7.0, st)) : named_ticks(p.fig->xtick_labels);
}

std::vector<Panel> layout(const Page& page, const Style& st, double& ylabel_mm) {
  const double page_w = page.width_px * st.px, page_h = page.height_px * st.px;
  const double em = st.em, num_h = kNumScale * em, gap = 0.45 * em;
  std::optional<Range> shared_data, unused;
  std::optional<std::pair<double, double>> shared_lim;
  for (const Figure* f : page.panels) {
    if (!page.share_x) break;
    for (const auto& s : f->series) extend(shared_data, unused, s.x, s.y);
    if (!shared_lim) shared_lim = f->xlim;
  }
  std::vector<Panel> panels;
  for (const Figure* f : page.panels) {
    Panel p;
    p.fig = f;
    std::optional<Range> dx, dy;
    for (const auto& s : f->series) extend(dx, dy, s.x, s.y);
    p.x = page.share_x ? axis_range(shared_data, shared_lim, kPad, "x")
                       : axis_range(dx, f->xlim, kPad, "x");
    p.y = axis_range(dy, f->ylim, kPad, "y");
    p.x_fixed = page.share_x || f->xlim.has_value();
    p.y_fixed = f->ylim.has_value();
    p.x_numbers = !page.share_x || f == page.panels.back();
    p.legend = !legend_labels(*f).empty();
    panels.push_back(p);
  }
  // The same legend on every panel is said once, beside the first.
  bool same = panels.size() > 1;
  for (const Panel& p : panels) same = same && legend_labels(*p.fig) == legend_labels(*panels.front().fig);
  if (same)
    for (std::size_t i = 1; i < panels.size(); ++i) panels[i].legend = false;
  // Vertical: decorations first, the rest shared equally by the plot areas. The y ticks
  // depend on the height and a power-of-ten label needs room on top, so settle that twice.
  const double title_band = page.title.empty() ? 0.0 : 2.1 * kTitleScale * em;
  double area_h = 1.0;
  for (int pass = 0; pass < 2; ++pass) {
    double decorations = title_band;
    for (Panel& p : panels) {
      p.xt = x_ticks(p, 0.8 * page_w, st);
      const bool label_row = !p.fig->xlabel.empty() || p.xt.exponent != 0;
      p.bottom =
          p.x_numbers ? gap + num_h + (label_row ? 0.35 * em + em : 0.0) + 0.4 * em : 0.8 * em;
      p.top = p.fig->title.empty() ? 0.9 * em : 0.5 * em + 1.3 * kTitleScale * em;
      if (pass > 0 && p.yt.exponent != 0) p.top = std::max(p.top, 0.3 * em + 1.5 * num_h);
      decorations += p.top + p.bottom;
    }
    area_h = std::max(1.0, (page_h - decorations) / static_cast<double>(panels.size()));
    // About one labelled y tick per 3 em: at least three on a short stacked panel.
    for (Panel& p : panels)
      p.yt = p.fig->ytick_labels.empty() ? y_ticks(p.y, tick_target(area_h, 3.0, st)) : named_ticks(p.fig->ytick_labels);
  }
  // Horizontal: the left margin fits the widest y numbers of any panel, so axes line up.
  bool any_ylabel = false;
  double numbers_w = 0.0;
  for (const Panel& p : panels) {
    any_ylabel = any_ylabel || !p.fig->ylabel.empty();
    numbers_w = std::max(numbers_w, widest(p.yt, num_h));
  }
  const double left = 0.5 * em + (any_ylabel ? 1.6 * em : 0.0) + numbers_w + gap;
  ylabel_mm = left - 1.0 * em;
  double right = 0.8 * em;
  // A legend outside sits right of the plot areas, in a column as wide as the widest.
  for (const Panel& p : panels)
    if (p.legend && p.fig->legend_place == Figure::LegendPlace::Outside)
      right = std::max(right, legend_size(*p.fig, st).first + (kLegendInset + 0.8) * em);
  for (int pass = 0; pass < 2; ++pass) {
    for (Panel& p : panels) {
      p.xt = x_ticks(p, page_w - left - right, st);
      if (!p.xt.labels.empty() && p.xt.at.back() > p.x.hi - 0.02 * p.x.span())
        right = std::max(right, 0.5 * widest(p.xt, num_h) + 0.3 * em);
    }
  }
  const double area_w = std::max(1.0, page_w - left - right);
  double cursor = page_h - title_band;
  for (Panel& p : panels) {
    cursor -= p.top;
    p.w = area_w;
    p.h = area_h;
    if (p.fig->equal_aspect) {
      fit_equal_aspect(p.x, p.y, p.x_fixed, p.y_fixed, p.w, p.h);
      p.xt = x_ticks(p, p.w, st);
      if (p.fig->ytick_labels.empty()) p.yt = y_ticks(p.y, tick_target(p.h, 3.0, st));
    }
    p.x0 = left + 0.5 * (area_w - p.w);  // an area shrunk for equal aspect stays centred
    p.y0 = cursor - area_h + 0.5 * (area_h - p.h);
    cursor -= area_h + p.bottom;
  }
  return panels;
}

// Marker outline around c: circle, square, triangle or diamond of similar area and radius
// r_mm; kx, ky convert mm to world units.
void marker(int shape, Point c, double r_mm, double kx, double ky, std::vector<PLFLT>& xs,
            std::vector<PLFLT>& ys) {
  xs.clear();
  ys.clear();
  auto add = [&](double u, double v) {
    xs.push_back(c.x + u * r_mm * kx);
    ys.push_back(c.y + v * r_mm * ky);
  };
  switch (shape % 4) {
    case 0: {
      // Corners by size: 6 for a 2 px dot (dense clouds have many), 12 at the default 4 px.
      const int n = std::clamp(static_cast<int>(3.0 * r_mm / kMmPerPx), 6, 24);
      for (int k = 0; k < n; ++k)
        add(std::cos(2.0 * std::numbers::pi * k / n), std::sin(2.0 * std::numbers::pi * k / n));
      break;
    }
    case 1: add(-0.89, -0.89), add(0.89, -0.89), add(0.89, 0.89), add(-0.89, 0.89); break;
    case 2: add(0.0, 1.3), add(-1.15, -0.7), add(1.15, -0.7); break;
    default: add(0.0, 1.25), add(1.25, 0.0), add(0.0, -1.25), add(-1.25, 0.0); break;
  }
}

// 4 px for the default width 2; thin series (dense clouds) get small dots.
double marker_radius(const Series& s, const Style& st) { return (1.6 * s.width + 0.8) * st.px; }

// Draws one series clipped to `box`; adds what it drew to `shapes` (if given) for placing
// the legend.
void draw_series(plstream& pl, const Series& s, std::size_t index, const Box& box, double kx,
                 double ky, const Style& st, std::vector<std::vector<Point>>* shapes) {
  const int key = series_key(s, index);
  pl.col0(kFirstSeries + key);
  std::vector<PLFLT> xs, ys;
  if (s.style != Series::Points) {
    pl.width(s.width);
    for (auto& line : visible_polylines(s.x, s.y, box)) {
      xs.clear();
      ys.clear();
      for (const Point& p : line) xs.push_back(p.x), ys.push_back(p.y);
      pl.line(static_cast<PLINT>(xs.size()), xs.data(), ys.data());
      if (shapes) shapes->push_back(std::move(line));
    }
  }
  if (s.style != Series::Line) {
    for (const Point& p : visible_points(s.x, s.y, box)) {
      marker(key, p, marker_radius(s, st), kx, ky, xs, ys);
      pl.fill(static_cast<PLINT>(xs.size()), xs.data(), ys.data());
      if (shapes) shapes->push_back({p});
    }
  }
}

// The legend, drawn with the window set to mm inside the plot area.
void draw_legend(plstream& pl, const Panel& p, const std::vector<std::vector<Point>>& shapes,
                 const Page& page, const Style& st) {
  const Figure& f = *p.fig;
  std::vector<std::size_t> entries;
  for (std::size_t i = 0; i < f.series.size(); ++i)
    if (!f.series[i].label.empty()) entries.push_back(i);
  if (!p.legend || entries.empty()) return;

  const double em = st.em * kLegendScale;
  const double pad = 0.55 * em, row = 1.45 * em, sample = 2.2 * em, gap = 0.6 * em;
  const auto [lw, lh] = legend_size(f, st);
  const double inset = kLegendInset * st.em;
  double x0 = 0, y0 = 0;
  if (f.legend_place == Figure::LegendPlace::Outside) {
    // A window in mm from the plot area's right edge to the page's, down to the page bottom,
    // so a shared legend taller than its panel runs on beside the next ones.
    const double page_w = page.width_px * st.px, page_h = page.height_px * st.px;
    const double left = p.x0 + p.w, top = p.y0 + p.h;
    pl.vpor(left / page_w, 1.0, 0.0, top / page_h);
    pl.wind(0.0, page_w - left, 0.0, top);
    x0 = inset;
    y0 = top - lh;
  } else {
    const Corner c = pick_legend_corner(shapes, {p.x, p.y}, (lw + inset) / p.w, (lh + inset) / p.h);
    const bool right = c == Corner::TopRight || c == Corner::BottomRight;
    const bool top = c == Corner::TopRight || c == Corner::TopLeft;
    x0 = right ? p.w - inset - lw : inset;
    y0 = top ? p.h - inset - lh : inset;
    pl.wind(0.0, p.w, 0.0, p.h);
  }
  std::array<PLFLT, 5> bx = {x0, x0 + lw, x0 + lw, x0, x0};
  std::array<PLFLT, 5> by = {y0, y0, y0 + lh, y0 + lh, y0};
  pl.col0(kBackground);
  pl.fill(4, bx.data(), by.data());
  pl.col0(kLegendEdge);
  pl.width(st.axis_w_px);
  pl.line(5, bx.data(), by.data());

  std::vector<PLFLT> xs, ys;
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const Series& s = f.series[entries[k]];
    const int key = series_key(s, entries[k]);
    const double yc = y0 + lh - pad - row * (static_cast<double>(k) + 0.5);
    const double xl = x0 + pad;
    pl.col0(kFirstSeries + key);
    if (s.style != Series::Points) {
      std::array<PLFLT, 2> lx = {xl, xl + sample}, ly = {yc, yc};
      pl.width(s.width);
      pl.line(2, lx.data(), ly.data());
    }
    if (s.style != Series::Line) {
      marker(key, {xl + 0.5 * sample, yc}, marker_radius(s, st), 1.0, 1.0, xs, ys);
      pl.fill(static_cast<PLINT>(xs.size()), xs.data(), ys.data());
    }
    pl.col0(kText);
    pl.schr(0.0, kLegendScale);
    pl.ptex(xl + sample + gap, yc, 1.0, 0.0, 0.0, literal(s.label).c_str());
    pl.schr(0.0, 1.0);
  }
}

void draw_panel(plstream& pl, const Panel& p, double ylabel_mm, const Page& page, const Style& st) {
  const Figure& f = *p.fig;
  const double page_w = page.width_px * st.px, page_h = page.height_px * st.px;
  const double em = st.em, num_h = kNumScale * em, gap = 0.45 * em;
  pl.vpor(p.x0 / page_w, (p.x0 + p.w) / page_w, p.y0 / page_h, (p.y0 + p.h) / page_h);
  pl.wind(p.x.lo, p.x.hi, p.y.lo, p.y.hi);
  pl.lsty(1);

  pl.col0(kGrid);  // grid first, so data and frame lie over it
  pl.width(st.grid_w_px);
  pl.box("g", p.xt.step, 0, "g", p.yt.step, 0);

  const bool legend = p.legend && f.legend_place == Figure::LegendPlace::Inside;  // needs the drawn shapes
  std::vector<std::vector<Point>> shapes;
  for (std::size_t i = 0; i < f.series.size(); ++i)
    draw_series(pl, f.series[i], i, {p.x, p.y}, p.x.span() / p.w, p.y.span() / p.h, st,
                legend ? &shapes : nullptr);

  pl.col0(kAxis);
  pl.width(st.axis_w_px);
  pl.smaj(0.4 * em, 1.0);
  pl.smin(0.22 * em, 1.0);
  pl.box("bcst", p.xt.step, p.xt.minor, "bcst", p.yt.step, p.yt.minor);
  // Our own tick numbers: their width is known, so the margins fit them.
  for (std::size_t i = 0; i < p.yt.at.size(); ++i)
    edge_text(pl, "lv", gap, (p.yt.at[i] - p.y.lo) / p.y.span(), 1.0, typeset(p.yt.labels[i]),
              kNumScale, st);
  if (p.yt.exponent != 0)
    edge_text(pl, "t", 0.3 * em + 0.5 * num_h, 0.0, 0.0, exponent_label(p.yt.exponent), kNumScale,
              st);
  const double label_row = gap + num_h + 0.35 * em + 0.5 * em;
  if (p.x_numbers) {
    for (std::size_t i = 0; i < p.xt.at.size(); ++i)
      edge_text(pl, "b", gap + 0.5 * num_h, (p.xt.at[i] - p.x.lo) / p.x.span(), 0.5,
                typeset(p.xt.labels[i]), kNumScale, st);
    if (p.xt.exponent != 0)
      edge_text(pl, "b", label_row, 1.0, 1.0, exponent_label(p.xt.exponent), kNumScale, st);
  }

  pl.col0(kText);
  if (p.x_numbers && !f.xlabel.empty())
    edge_text(pl, "b", label_row, 0.5, 0.5, literal(f.xlabel), 1.0, st);
  if (!f.ylabel.empty()) edge_text(pl, "l", ylabel_mm, 0.5, 0.5, literal(f.ylabel), 1.0, st);
  if (!f.title.empty())
    edge_text(pl, "t", 0.5 * em + 0.5 * kTitleScale * em, 0.5, 0.5, literal(f.title), kTitleScale,
              st);
  if (p.legend) draw_legend(pl, p, shapes, page, st);
}

}  // namespace

void validate(const Page& page) {
  if (page.panels.empty()) throw InputError("a figure needs at least one panel");
  for (const Figure* f : page.panels) {
    for (const auto& s : f->series) {
      if (s.x.size() != s.y.size())
        throw InputError(fmt::format("plot series '{}' has {} x values but {} y values", s.label,
                                     s.x.size(), s.y.size()));
      if (!(s.width > 0.0 && s.width <= 50.0))
        throw InputError(
            fmt::format("plot series '{}' has line width {}; expected (0, 50]", s.label, s.width));
    }
    axis_range(std::nullopt, f->xlim, kPad, "x");  // throws for unusable limits
    axis_range(std::nullopt, f->ylim, kPad, "y");
  }
}

void set_colours(plstream& pl) {
  std::array<PLINT, kColours.size()> r{}, g{}, b{};
  for (std::size_t i = 0; i < kColours.size(); ++i)
    r[i] = kColours[i].r, g[i] = kColours[i].g, b[i] = kColours[i].b;
  pl.scmap0(r.data(), g.data(), b.data(), static_cast<PLINT>(kColours.size()));
}

void draw_page(plstream& pl, const Page& page) {
  const Style st = style_for(page);
  double ylabel_mm = 0.0;
  const std::vector<Panel> panels = layout(page, st, ylabel_mm);
  pl.schr(st.em / kEmPerChr, 1.0);
  pl.adv(0);
  if (!page.title.empty()) {
    const double page_w = page.width_px * st.px, page_h = page.height_px * st.px;
    pl.vpor(0.0, 1.0, 0.0, 1.0);
    pl.wind(0.0, page_w, 0.0, page_h);
    pl.col0(kText);
    pl.schr(0.0, kTitleScale);
    pl.ptex(0.5 * page_w, page_h - 1.1 * kTitleScale * st.em, 1.0, 0.0, 0.5,
            literal(page.title).c_str());
    pl.schr(0.0, 1.0);
  }
  for (const Panel& p : panels) draw_panel(pl, p, ylabel_mm, page, st);
}

nlohmann::json describe_page(const Page& page) {
  const Style st = style_for(page);
  double ylabel_mm = 0.0;
  const std::vector<Panel> panels = layout(page, st, ylabel_mm);
  nlohmann::json j;
  j["title"] = page.title;
  j["width_px"] = page.width_px;
  j["height_px"] = page.height_px;
  j["tick_label_pt"] = kNumScale * st.em / kMmPerPx;  // the cairo devices: 1 px = 1 pt
  j["panels"] = nlohmann::json::array();
  for (const Panel& p : panels) {
    const Figure& f = *p.fig;
    nlohmann::json q{{"title", f.title},
                     {"xlabel", p.x_numbers ? f.xlabel : std::string{}},
                     {"x_numbers", p.x_numbers},
                     {"ylabel", f.ylabel},
                     {"named_yticks", !f.ytick_labels.empty()},
                     {"named_xticks", !f.xtick_labels.empty()},
                     {"xticks", p.xt.at.size()},
                     {"yticks", p.yt.at.size()},
                     {"plot_mm", {p.x0, p.y0, p.w, p.h}},
                     {"legend", nullptr}};
    if (p.legend) {
      const auto [lw, lh] = legend_size(f, st);
      if (f.legend_place == Figure::LegendPlace::Outside)
        q["legend"] = {{"place", "outside"}, {"box_mm", {p.x0 + p.w + kLegendInset * st.em, p.y0 + p.h - lh, lw, lh}}};
      else
        q["legend"] = {{"place", "inside"}};
    }
    j["panels"].push_back(q);
  }
  return j;
}

}  // namespace blaberus::plot::detail
