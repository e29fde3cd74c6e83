#include "plot/geometry.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "common/errors.h"

namespace blaberus::plot::detail {

bool usable(double v) { return std::isfinite(v) && std::abs(v) <= kMaxAbs; }

void extend(std::optional<Range>& rx, std::optional<Range>& ry, std::span<const double> x,
            std::span<const double> y) {
  auto grow = [](std::optional<Range>& r, double v) {
    if (!r) r = Range{v, v};
    r->lo = std::min(r->lo, v);
    r->hi = std::max(r->hi, v);
  };
  const std::size_t n = std::min(x.size(), y.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (!usable(x[i]) || !usable(y[i])) continue;
    grow(rx, x[i]);
    grow(ry, y[i]);
  }
}

// True when [lo, hi] is too narrow to label: equal ends, or a span lost in rounding (PLplot
// would print the same tick label many times over).
static bool degenerate(double lo, double hi) {
  return !(hi - lo > 1e-12 * std::max(std::abs(lo), std::abs(hi)));
}

Range axis_range(const std::optional<Range>& data,
                 const std::optional<std::pair<double, double>>& limits, double pad,
                 const char* axis) {
  if (limits) {
    const auto [lo, hi] = *limits;
    if (!usable(lo) || !usable(hi) || lo >= hi || degenerate(lo, hi))
      throw InputError(
          fmt::format("{} limits [{}, {}] must be finite with low < high", axis, lo, hi));
    return {lo, hi};
  }
  if (!data) return {0.0, 1.0};
  const double lo = data->lo, hi = data->hi;
  if (degenerate(lo, hi)) {
    const double c = 0.5 * (lo + hi);
    const double half = std::abs(c) > 1e-100 ? 0.05 * std::abs(c) : 1.0;
    return {c - half, c + half};
  }
  const double p = (hi - lo) * pad;
  return {lo - p, hi + p};
}

Ticks make_ticks(const Range& r, int target) {
  Ticks t;
  const double raw = r.span() / std::max(1, target);
  if (!(raw > 0.0) || !std::isfinite(raw)) return t;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / mag;
  const int mant = norm < 1.5 ? 1 : norm < 3.5 ? 2 : norm < 7.5 ? 5 : 10;
  t.step = mant * mag;
  t.minor = mant == 2 ? 4 : 5;
  const double eps = 1e-9 * t.step;
  for (double k = std::ceil((r.lo - eps) / t.step); k * t.step <= r.hi + eps; k += 1.0)
    t.at.push_back(std::abs(k) < 0.5 ? 0.0 : k * t.step);  // exact zero: no "-0"
  if (t.at.empty()) return t;
  // Very large or small numbers get a shared power of ten, as matplotlib does.
  const double big = std::max(std::abs(t.at.front()), std::abs(t.at.back()));
  if (big >= 1e5 || (big > 0.0 && big < 1e-3))
    t.exponent = static_cast<int>(std::floor(std::log10(big)));
  const double unit = std::pow(10.0, t.exponent);
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(t.step / unit) + 1e-9)));
  for (double v : t.at) t.labels.push_back(fmt::format("{:.{}f}", v / unit, decimals));
  return t;
}

bool clip_segment(Point& a, Point& b, const Box& box) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  double t0 = 0.0, t1 = 1.0;
  // One boundary: p is the direction component toward it, q the room left before it.
  auto edge = [&](double p, double q) {
    if (p == 0.0) return q >= 0.0;
    const double r = q / p;
    if (p < 0.0) {
      if (r > t1) return false;
      t0 = std::max(t0, r);
    } else {
      if (r < t0) return false;
      t1 = std::min(t1, r);
    }
    return true;
  };
  if (!edge(-dx, a.x - box.x.lo) || !edge(dx, box.x.hi - a.x) || !edge(-dy, a.y - box.y.lo) ||
      !edge(dy, box.y.hi - a.y))
    return false;
  // Untouched ends are kept bit-exact so the caller can chain segments into one polyline.
  const Point a0 = a;
  if (t1 < 1.0) b = {a0.x + t1 * dx, a0.y + t1 * dy};
  if (t0 > 0.0) a = {a0.x + t0 * dx, a0.y + t0 * dy};
  return true;
}

std::vector<std::vector<Point>> visible_polylines(std::span<const double> x,
                                                  std::span<const double> y, const Box& box) {
  std::vector<std::vector<Point>> out;
  std::vector<Point> cur;
  auto flush = [&] {
    if (cur.size() >= 2) out.push_back(std::move(cur));
    cur.clear();
  };
  const std::size_t n = std::min(x.size(), y.size());
  std::optional<Point> prev;
  for (std::size_t i = 0; i < n; ++i) {
    if (!usable(x[i]) || !usable(y[i])) {
      flush();
      prev.reset();
      continue;
    }
    const Point p{x[i], y[i]};
    if (prev) {
      Point a = *prev, b = p;
      if (clip_segment(a, b, box)) {
        // A new piece starts where the line re-enters the box.
        if (cur.empty() || cur.back().x != a.x || cur.back().y != a.y) {
          flush();
          cur.push_back(a);
        }
        cur.push_back(b);
      } else {
        flush();
      }
    }
    prev = p;
  }
  flush();
  return out;
}

std::vector<Point> visible_points(std::span<const double> x, std::span<const double> y,
                                  const Box& box) {
  std::vector<Point> out;
  const std::size_t n = std::min(x.size(), y.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (usable(x[i]) && usable(y[i]) && box.x.contains(x[i]) && box.y.contains(y[i]))
      out.push_back({x[i], y[i]});
  }
  return out;
}

void fit_equal_aspect(Range& x, Range& y, bool x_fixed, bool y_fixed, double& w_mm, double& h_mm) {
  if (w_mm <= 0.0 || h_mm <= 0.0) return;
  const double sx = x.span() / w_mm, sy = y.span() / h_mm;  // data units per mm
  auto widen = [](Range& r, double len) {
    const double c = 0.5 * (r.lo + r.hi);
    r = {c - 0.5 * len, c + 0.5 * len};
  };
  if (sx < sy) {
    if (!x_fixed)
      widen(x, sy * w_mm);
    else
      w_mm = x.span() / sy;
  } else if (sy < sx) {
    if (!y_fixed)
      widen(y, sx * h_mm);
    else
      h_mm = y.span() / sx;
  }
}

std::string valid_utf8(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    const std::size_t len = c < 0x80       ? 1
                            : c >> 5 == 6  ? 2
                            : c >> 4 == 14 ? 3
                            : c >> 3 == 30 ? 4
                                           : 0;
    bool ok = len > 0 && i + len <= s.size();
    char32_t cp = len == 1 ? c : len == 2 ? c & 0x1F : len == 3 ? c & 0x0F : c & 0x07;
    for (std::size_t k = 1; ok && k < len; ++k) {
      const auto cc = static_cast<unsigned char>(s[i + k]);
      ok = (cc & 0xC0) == 0x80;
      cp = cp << 6 | (cc & 0x3F);
    }
    // Overlong forms, UTF-16 surrogates and values past U+10FFFF are malformed too.
    static constexpr std::array<char32_t, 5> kMin = {0, 0, 0x80, 0x800, 0x10000};
    ok = ok && cp >= kMin[len] && cp <= 0x10FFFF && !(cp >= 0xD800 && cp <= 0xDFFF);
    if (!ok) {
      out += "\xEF\xBF\xBD";
      ++i;
      continue;
    }
    if (c < 0x20)
      out += ' ';
    else
      out.append(s.substr(i, len));
    i += len;
  }
  return out;
}

double text_width_em(std::string_view s) {
  // DejaVu Sans advance widths of ' '..'~' in 1/2048 em.
  static constexpr std::array<short, 95> kAscii = {
      651,  821,  942,  1716, 1303, 1946, 1597, 563,  799,  799,  1024, 1716, 651,  739,
      651,  690,  1303, 1303, 1303, 1303, 1303, 1303, 1303, 1303, 1303, 1303, 690,  690,
      1716, 1716, 1716, 1087, 2048, 1401, 1405, 1430, 1577, 1294, 1178, 1587, 1540, 604,
      604,  1343, 1141, 1767, 1532, 1612, 1235, 1612, 1423, 1300, 1251, 1499, 1401, 2025,
      1403, 1251, 1403, 799,  690,  799,  1716, 1024, 1024, 1255, 1300, 1126, 1300, 1260,
      721,  1300, 1298, 569,  569,  1186, 569,  1995, 1298, 1253, 1300, 1300, 842,  1067,
      803,  1298, 1212, 1675, 1212, 1212, 1075, 1303, 690,  1303, 1716};
  double em = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (s.substr(i, 3) == "\xE2\x88\x92") {  // U+2212 minus, used in tick labels
      em += 0.838;
      i += 2;
    } else if (c >= 32 && c < 127) {
      em += kAscii[c - 32] / 2048.0;
    } else if (c >= 0xC0) {         // lead byte of a multi-byte character
      em += c >= 0xE3 ? 1.0 : 0.7;  // CJK and beyond are full width; Greek, symbols narrower
    }                               // continuation bytes and control characters add nothing
  }
  return em;
}

Corner pick_legend_corner(const std::vector<std::vector<Point>>& shapes, const Box& box,
                          double w_frac, double h_frac) {
  const double w = w_frac * box.x.span(), h = h_frac * box.y.span();
  std::size_t total = 0;
  for (const auto& s : shapes) total += s.size();
  // Enough samples to see where the data is without costing much on long recordings.
  const std::size_t stride = std::max<std::size_t>(1, total / 20000);
  constexpr std::array<Corner, 4> order = {Corner::TopRight, Corner::TopLeft, Corner::BottomRight,
                                           Corner::BottomLeft};
  Corner best = Corner::TopRight;
  std::size_t best_hits = SIZE_MAX;
  for (Corner c : order) {
    const bool right = c == Corner::TopRight || c == Corner::BottomRight;
    const bool top = c == Corner::TopRight || c == Corner::TopLeft;
    const Box r{right ? Range{box.x.hi - w, box.x.hi} : Range{box.x.lo, box.x.lo + w},
                top ? Range{box.y.hi - h, box.y.hi} : Range{box.y.lo, box.y.lo + h}};
    std::size_t hits = 0;
    for (const auto& s : shapes) {
      if (s.size() == 1) {
        hits += r.x.contains(s[0].x) && r.y.contains(s[0].y);
        continue;
      }
      for (std::size_t i = stride; i < s.size(); i += stride) {
        Point a = s[i - stride], b = s[i];
        hits += clip_segment(a, b, r);
      }
    }
    if (hits < best_hits) {
      best = c;
      best_hits = hits;
    }
  }
  return best;
}

}  // namespace blaberus::plot::detail
