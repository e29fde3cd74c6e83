// What the figures look like, checked on decoded PNG pixels: the restyled colours, text at
// the size asked for, equal aspect, gaps at NaN. Needs libpng (PNG::PNG) linked.
#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>

#include "plot/figure.h"

namespace blaberus::plot {
namespace {

namespace fs = std::filesystem;

struct Image {
  int w = 0, h = 0;
  std::vector<std::uint8_t> rgba;  // row-major, 4 bytes a pixel
  std::array<int, 3> at(int x, int y) const {
    const auto* p = &rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
                           static_cast<std::size_t>(x)) *
                          4];
    return {p[0], p[1], p[2]};
  }
};

Image decode(const fs::path& p) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  Image out;
  if (!png_image_begin_read_from_file(&img, p.c_str())) return out;
  img.format = PNG_FORMAT_RGBA;
  out.rgba.resize(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, out.rgba.data(), 0, nullptr)) return {};
  out.w = static_cast<int>(img.width);
  out.h = static_cast<int>(img.height);
  return out;
}

bool near(const std::array<int, 3>& c, int r, int g, int b, int tol = 6) {
  return std::abs(c[0] - r) <= tol && std::abs(c[1] - g) <= tol && std::abs(c[2] - b) <= tol;
}

// Bounding box {x0, y0, x1, y1} of the pixels matching `pred` (x1 < x0 when none).
template <class Pred>
std::array<int, 4> bbox(const Image& im, Pred pred, int y_from = 0, int y_to = -1) {
  std::array<int, 4> b = {im.w, im.h, -1, -1};
  for (int y = y_from; y < (y_to < 0 ? im.h : y_to); ++y)
    for (int x = 0; x < im.w; ++x)
      if (pred(im.at(x, y)))
        b = {std::min(b[0], x), std::min(b[1], y), std::max(b[2], x), std::max(b[3], y)};
  return b;
}

class PlotPng : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("blaberus_plotpng_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  Image render(const Figure& f, const std::string& name) {
    save_figure(f, dir_ / name);
    return decode(dir_ / (name + ".png"));
  }
  fs::path dir_;
};

TEST_F(PlotPng, WhiteBackgroundPaletteColoursAndNoPlplotDefaults) {
  Figure f;
  f.title = "Colours";
  for (int k = 0; k < 2; ++k) {
    Series s;
    s.label = "series " + std::to_string(k);
    s.width = 3.0;
    for (int i = 0; i <= 50; ++i) s.x.push_back(i), s.y.push_back(std::sin(i * 0.2) + k);
    f.series.push_back(s);
  }
  const Image im = render(f, "colours");
  ASSERT_EQ(im.w, 1000);
  ASSERT_EQ(im.h, 750);
  for (auto [x, y] : {std::pair{0, 0}, {999, 0}, {0, 749}, {999, 749}})
    EXPECT_TRUE(near(im.at(x, y), 255, 255, 255, 0)) << x << "," << y;
  std::size_t blue = 0, vermillion = 0, plplot_red = 0, plplot_yellow = 0, black_bg = 0;
  for (int y = 0; y < im.h; ++y)
    for (int x = 0; x < im.w; ++x) {
      const auto c = im.at(x, y);
      blue += near(c, 0, 114, 178);
      vermillion += near(c, 213, 94, 0);
      plplot_red += near(c, 255, 0, 0, 30);
      plplot_yellow += near(c, 255, 255, 0, 30);
      black_bg += near(c, 0, 0, 0, 0);
    }
  EXPECT_GT(blue, 500u);  // series 0 in Okabe-Ito blue
  EXPECT_GT(vermillion, 500u);
  EXPECT_EQ(plplot_red, 0u);  // PLplot's default red axes and yellow are gone
  EXPECT_EQ(plplot_yellow, 0u);
  EXPECT_LT(black_bg, 50u);  // and so is its black page
}

TEST_F(PlotPng, TextComesOutAtTheIntendedSize) {
  // Body text is 2.2% of 1000 px = 22 px; DejaVu Sans capitals are 0.73 em tall. This pins
  // the 4/3 factor between PLplot's character height and cairo's font size.
  Figure f;
  f.xlabel = "HHHHHHHHHH";
  const Image im = render(f, "text");
  auto dark = [](const std::array<int, 3>& c) { return c[0] < 60 && c[1] < 60 && c[2] < 60; };
  const auto b = bbox(im, dark, im.h - 60, im.h);  // the x label row, below the numbers
  ASSERT_GE(b[2], b[0]) << "no x label found";
  const int cap = b[3] - b[1] + 1;
  EXPECT_NEAR(cap, 0.73 * 22, 2.5);
  EXPECT_NEAR(b[2] - b[0] + 1, 10 * 0.752 * 22 - 0.2 * 22, 15);  // ten H advances
  const int centre = (b[0] + b[2]) / 2;  // under the middle of the plot area, which sits
  EXPECT_GT(centre, 480);                // a little right of the page's for the y numbers
  EXPECT_LT(centre, 560);
}

TEST_F(PlotPng, EqualAspectKeepsCirclesRound) {
  Figure f;
  f.equal_aspect = true;
  f.legend = false;
  Series s;
  for (int i = 0; i <= 200; ++i) {
    const double a = 2 * std::numbers::pi * i / 200;
    s.x.push_back(3.0 + std::cos(a));
    s.y.push_back(-2.0 + std::sin(a));
  }
  f.series.push_back(s);
  const Image im = render(f, "circle");
  const auto b = bbox(im, [](const std::array<int, 3>& c) { return near(c, 0, 114, 178, 40); });
  ASSERT_GE(b[2], b[0]);
  const int w = b[2] - b[0], h = b[3] - b[1];
  EXPECT_GT(h, 400);  // the circle fills the height
  EXPECT_NEAR(w, h, 3);
}

TEST_F(PlotPng, NaNBreaksTheLine) {
  Figure f;
  f.legend = false;
  Series s;
  s.width = 4.0;
  s.x = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  s.y = {1, 1, 1, 1, 1, std::numeric_limits<double>::quiet_NaN(), 1, 1, 1, 1, 1};
  f.series.push_back(s);
  f.ylim = std::pair{0.0, 2.0};
  const Image im = render(f, "gap");
  auto blue = [](const std::array<int, 3>& c) { return near(c, 0, 114, 178, 40); };
  const auto b = bbox(im, blue);
  ASSERT_GE(b[2], b[0]);
  const int y = (b[1] + b[3]) / 2;
  // Columns around x = 5 (the middle of the drawn line) must be free of the line.
  const int mid = (b[0] + b[2]) / 2;
  for (int x = mid - 20; x <= mid + 20; ++x) EXPECT_FALSE(blue(im.at(x, y))) << x;
  EXPECT_TRUE(blue(im.at(b[0] + 10, y)));
  EXPECT_TRUE(blue(im.at(b[2] - 10, y)));
}

}  // namespace
}  // namespace blaberus::plot
