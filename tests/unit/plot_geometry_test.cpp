// The PLplot-free arithmetic of plot/: ranges, ticks, clipping, legend placement.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/errors.h"
#include "plot/geometry.h"

namespace blaberus::plot::detail {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(PlotRange, SkipsPointsWithAnyUnusableCoordinate) {
  std::optional<Range> rx, ry;
  const std::vector<double> x = {1.0, kNaN, 3.0, 4.0, 1e200};
  const std::vector<double> y = {10.0, 50.0, kInf, 20.0, 0.0};
  extend(rx, ry, x, y);
  ASSERT_TRUE(rx && ry);
  EXPECT_EQ(rx->lo, 1.0);
  EXPECT_EQ(rx->hi, 4.0);  // x=3 had y=inf, x=1e200 is beyond kMaxAbs
  EXPECT_EQ(ry->lo, 10.0);
  EXPECT_EQ(ry->hi, 20.0);  // y=50 had x=NaN
}

TEST(PlotRange, NoUsableDataLeavesRangeEmpty) {
  std::optional<Range> rx, ry;
  const std::vector<double> nan = {kNaN, kNaN};
  extend(rx, ry, nan, nan);
  EXPECT_FALSE(rx);
  const Range r = axis_range(rx, std::nullopt, 0.03, "x");
  EXPECT_EQ(r.lo, 0.0);
  EXPECT_EQ(r.hi, 1.0);
}

TEST(PlotRange, PadsDataAndWidensDegenerateRanges) {
  const Range padded = axis_range(Range{0.0, 10.0}, std::nullopt, 0.05, "x");
  EXPECT_DOUBLE_EQ(padded.lo, -0.5);
  EXPECT_DOUBLE_EQ(padded.hi, 10.5);

  const Range single = axis_range(Range{5.0, 5.0}, std::nullopt, 0.03, "x");
  EXPECT_LT(single.lo, 5.0);
  EXPECT_GT(single.hi, 5.0);
  EXPECT_DOUBLE_EQ(single.lo + single.hi, 10.0);  // centred on the value

  const Range zero = axis_range(Range{0.0, 0.0}, std::nullopt, 0.03, "y");
  EXPECT_EQ(zero.lo, -1.0);
  EXPECT_EQ(zero.hi, 1.0);

  // A span lost in rounding is as degenerate as none at all.
  const Range tiny = axis_range(Range{1e9, 1e9 + 1e-6}, std::nullopt, 0.03, "y");
  EXPECT_GT(tiny.span(), 1.0);
}

TEST(PlotRange, UserLimitsAreKeptOrRejected) {
  const Range r = axis_range(Range{0.0, 100.0}, std::pair{2.0, 3.0}, 0.03, "x");
  EXPECT_EQ(r.lo, 2.0);
  EXPECT_EQ(r.hi, 3.0);
  EXPECT_THROW(axis_range(std::nullopt, std::pair{3.0, 3.0}, 0.03, "x"), InputError);
  EXPECT_THROW(axis_range(std::nullopt, std::pair{3.0, 2.0}, 0.03, "x"), InputError);
  EXPECT_THROW(axis_range(std::nullopt, std::pair{kNaN, 2.0}, 0.03, "y"), InputError);
  EXPECT_THROW(axis_range(std::nullopt, std::pair{0.0, kInf}, 0.03, "y"), InputError);
}

TEST(PlotTicks, NiceStepsAndConsistentLabels) {
  const Ticks t = make_ticks({-0.03, 1.03}, 5);
  EXPECT_DOUBLE_EQ(t.step, 0.2);
  ASSERT_EQ(t.at.size(), 6u);
  EXPECT_EQ(t.labels.front(), "0.0");  // exact zero, no "-0.0"
  EXPECT_EQ(t.labels.back(), "1.0");
  EXPECT_EQ(t.exponent, 0);
  EXPECT_EQ(t.minor, 4);

  const Ticks neg = make_ticks({-1.0, 1.0}, 4);
  EXPECT_EQ(neg.labels.front(), "-1.0");
  for (const auto& l : neg.labels) EXPECT_NE(l, "-0.0");
}

TEST(PlotTicks, LargeAndSmallNumbersShareAPowerOfTen) {
  const Ticks big = make_ticks({1.7e7, 2.3e7}, 6);
  EXPECT_EQ(big.exponent, 7);
  EXPECT_EQ(big.labels.front(), "1.7");

  const Ticks small = make_ticks({-3e-5, 3e-5}, 6);
  EXPECT_EQ(small.exponent, -5);
  EXPECT_EQ(small.labels.back(), "3");

  const Ticks plain = make_ticks({0.0, 12000.0}, 6);
  EXPECT_EQ(plain.exponent, 0);
  EXPECT_EQ(plain.labels.back(), "12000");
}

TEST(PlotClip, SegmentsAreCutAtTheBox) {
  const Box box{{0.0, 1.0}, {0.0, 1.0}};
  Point a{-1.0, 0.5}, b{2.0, 0.5};
  ASSERT_TRUE(clip_segment(a, b, box));
  EXPECT_DOUBLE_EQ(a.x, 0.0);
  EXPECT_DOUBLE_EQ(b.x, 1.0);

  Point c{2.0, 2.0}, d{3.0, 5.0};
  EXPECT_FALSE(clip_segment(c, d, box));

  Point e{0.25, 0.25}, f{0.75, 0.5};  // inside: untouched, bit for bit
  ASSERT_TRUE(clip_segment(e, f, box));
  EXPECT_EQ(e.x, 0.25);
  EXPECT_EQ(f.y, 0.5);
}

TEST(PlotClip, PolylinesBreakAtNaNAndAtTheBoxEdge) {
  const Box box{{0.0, 10.0}, {0.0, 10.0}};
  const std::vector<double> x = {1, 2, 3, 4, 5, 6, 7};
  const std::vector<double> y = {1, 2, kNaN, 4, 5, 20, 6};
  const auto lines = visible_polylines(x, y, box);
  // [1,2] | NaN | [4,5,exit at y=10] | re-enter at y=10 -> 7
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0].size(), 2u);
  EXPECT_EQ(lines[1].size(), 3u);
  EXPECT_DOUBLE_EQ(lines[1].back().y, 10.0);
  EXPECT_DOUBLE_EQ(lines[2].front().y, 10.0);
  EXPECT_EQ(lines[2].back().x, 7.0);

  // Far-out values are clipped here, never handed to PLplot.
  const std::vector<double> fx = {0.0, 1e12}, fy = {5.0, 5.0};
  const auto far = visible_polylines(fx, fy, box);
  ASSERT_EQ(far.size(), 1u);
  EXPECT_DOUBLE_EQ(far[0].back().x, 10.0);

  EXPECT_TRUE(visible_polylines({}, {}, box).empty());
  const std::vector<double> one = {1.0};
  EXPECT_TRUE(visible_polylines(one, one, box).empty());  // a lone point is not a line
}

TEST(PlotClip, VisiblePointsSkipUnusableAndOutside) {
  const Box box{{0.0, 1.0}, {0.0, 1.0}};
  const std::vector<double> x = {0.5, kNaN, 2.0, 0.1}, y = {0.5, 0.5, 0.5, kInf};
  const auto pts = visible_points(x, y, box);
  ASSERT_EQ(pts.size(), 1u);
  EXPECT_EQ(pts[0].x, 0.5);
}

TEST(PlotAspect, WidensTheFreeRangeOrShrinksTheArea) {
  Range x{0.0, 1.0}, y{0.0, 1.0};
  double w = 200.0, h = 100.0;  // mm: x would get 2x the length per unit
  fit_equal_aspect(x, y, false, false, w, h);
  EXPECT_DOUBLE_EQ(x.span() / w, y.span() / h);
  EXPECT_DOUBLE_EQ(x.lo + x.hi, 1.0);  // widened around its centre
  EXPECT_EQ(w, 200.0);

  Range fx{0.0, 1.0}, fy{0.0, 1.0};
  double fw = 200.0, fh = 100.0;
  fit_equal_aspect(fx, fy, true, false, fw, fh);  // x fixed: the area narrows instead
  EXPECT_EQ(fx.hi, 1.0);
  EXPECT_DOUBLE_EQ(fw, 100.0);
}

TEST(PlotText, WidthEstimateOrdersStrings) {
  EXPECT_EQ(text_width_em(""), 0.0);
  EXPECT_GT(text_width_em("WWW"), text_width_em("iii"));
  EXPECT_NEAR(text_width_em("0123456789"), 10 * 0.636, 0.01);
  EXPECT_NEAR(text_width_em("\xE2\x88\x92"), 0.838, 1e-9);  // U+2212 counts once
  EXPECT_GT(text_width_em("θ (rad)"), text_width_em(" (rad)"));
}

TEST(PlotText, MalformedUtf8IsReplacedNotPassedOn) {
  EXPECT_EQ(valid_utf8("µm/s² θ"), "µm/s² θ");
  const std::string bad = valid_utf8("a\xff b\xe2\x82");  // stray byte, cut-off sequence
  EXPECT_EQ(bad, "a\xEF\xBF\xBD b\xEF\xBF\xBD\xEF\xBF\xBD");
  EXPECT_EQ(valid_utf8("\xC0\xAF"), "\xEF\xBF\xBD\xEF\xBF\xBD");  // overlong '/'
  EXPECT_EQ(valid_utf8("\xED\xA0\x80").find("\xED"), std::string::npos);  // surrogate
  EXPECT_EQ(valid_utf8("line\nbreak\t"), "line break ");
}

TEST(PlotLegend, PicksTheEmptiestCorner) {
  const Box box{{0.0, 10.0}, {0.0, 10.0}};
  // A line across the top: the legend goes to a bottom corner.
  const std::vector<std::vector<Point>> top_line = {{{0.0, 9.5}, {10.0, 9.5}}};
  const Corner c = pick_legend_corner(top_line, box, 0.3, 0.2);
  EXPECT_TRUE(c == Corner::BottomRight || c == Corner::BottomLeft);
  // Markers crowding the right: the legend goes left.
  std::vector<std::vector<Point>> right_points;
  for (int i = 0; i <= 10; ++i) right_points.push_back({{9.5, static_cast<double>(i)}});
  const Corner d = pick_legend_corner(right_points, box, 0.3, 0.2);
  EXPECT_TRUE(d == Corner::TopLeft || d == Corner::BottomLeft);
  EXPECT_EQ(pick_legend_corner({}, box, 0.3, 0.2), Corner::TopRight);  // the default
}

}  // namespace
}  // namespace blaberus::plot::detail
