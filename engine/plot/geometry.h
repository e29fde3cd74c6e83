#pragma once
// The arithmetic behind a figure: data ranges, clipping and layout choices. It is kept free
// of PLplot so it can be tested on its own, and so that only finite, in-range coordinates
// ever reach PLplot (which maps world coordinates to 16-bit device integers and produces
// garbage, not errors, on NaN, inf or far-out values).
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace blaberus::plot::detail {

// Values beyond this magnitude are treated like NaN: their spans would overflow.
inline constexpr double kMaxAbs = 1e150;
bool usable(double v);

struct Range {
  double lo = 0.0, hi = 1.0;
  double span() const { return hi - lo; }
  bool contains(double v) const { return v >= lo && v <= hi; }
};

struct Point {
  double x = 0.0, y = 0.0;
};

struct Box {
  Range x, y;
};

// Grows rx, ry to cover the points whose x and y are both usable (they stay empty if there
// are none).
void extend(std::optional<Range>& rx, std::optional<Range>& ry, std::span<const double> x,
            std::span<const double> y);

// The axis range to draw: `limits` if given (must be finite with lo < hi, else InputError
// naming `axis`), otherwise the data padded by `pad` of its span on each side. No data gives
// [0, 1]; a single value v gives v +- 5% (or +-1 around 0) so the axis is never empty.
Range axis_range(const std::optional<Range>& data,
                 const std::optional<std::pair<double, double>>& limits, double pad,
                 const char* axis);

// Axis ticks at "nice" steps (1, 2 or 5 x 10^k), about `target` of them over `r`.
struct Ticks {
  double step = 1.0;                // major tick spacing; ticks sit at multiples of it
  int minor = 5;                    // minor intervals per major one
  std::vector<double> at;           // major ticks inside r
  std::vector<std::string> labels;  // their numbers: all with the same decimals, no "-0"
  int exponent = 0;                 // non-zero: labels are in units of 10^exponent
};
Ticks make_ticks(const Range& r, int target);

// Liang-Barsky: clips segment a-b to `box` in place; false if nothing of it is inside.
bool clip_segment(Point& a, Point& b, const Box& box);

// The polylines of a series as PLplot should draw them: broken at unusable points (a gap, as
// matplotlib does) and clipped to `box`. A lone usable point between gaps is dropped.
std::vector<std::vector<Point>> visible_polylines(std::span<const double> x,
                                                  std::span<const double> y, const Box& box);

// The usable points of a series that lie inside `box` (marker positions).
std::vector<Point> visible_points(std::span<const double> x, std::span<const double> y,
                                  const Box& box);

// Equal aspect: one data unit gets the same length on both axes. Widens a free range around
// its centre where possible; where the range to widen is fixed by the caller, shrinks that
// side of the plot area instead. w_mm, h_mm: plot area size, updated in place.
void fit_equal_aspect(Range& x, Range& y, bool x_fixed, bool y_fixed, double& w_mm, double& h_mm);

// `s` as valid UTF-8 for PLplot (which aborts on malformed text) and XML: malformed bytes
// become U+FFFD, control characters a space.
std::string valid_utf8(std::string_view s);

// Width of UTF-8 text in units of the font size, from DejaVu Sans advance widths (PLplot
// exposes no string-width query). Errs on the wide side for unknown glyphs.
double text_width_em(std::string_view utf8);

enum class Corner { TopRight, TopLeft, BottomRight, BottomLeft };

// The corner where a legend reaching w_frac x h_frac of the plot area in from the corner
// (its inset included) hides the least data: the fewest segments and markers crossing it.
// `shapes` are polylines, or single points for markers. Ties keep the order TopRight,
// TopLeft, BottomRight, BottomLeft.
Corner pick_legend_corner(const std::vector<std::vector<Point>>& shapes, const Box& box,
                          double w_frac, double h_frac);

}  // namespace blaberus::plot::detail
