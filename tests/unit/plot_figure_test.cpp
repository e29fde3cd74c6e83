// Figures on disk: formats, sizes, atomic output, hostile data, and PLplot's failure modes
// turned into exceptions instead of exit() or a prompt on stdin.
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <plstream.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <thread>

#include "common/errors.h"
#include "plot/figure.h"
#include "plot/plplot_stream.h"

namespace blaberus::plot {
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::uint32_t be32(const std::string& b, std::size_t at) {
  auto u = [&](std::size_t i) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + i]));
  };
  return u(0) << 24 | u(1) << 16 | u(2) << 8 | u(3);
}

// Checks signature, IHDR size and the closing IEND chunk straight from the bytes.
void expect_png(const fs::path& p, std::uint32_t w, std::uint32_t h) {
  ASSERT_TRUE(fs::exists(p)) << p;
  const std::string b = slurp(p);
  ASSERT_GT(b.size(), 100u);
  EXPECT_EQ(b.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(b.substr(12, 4), "IHDR");
  EXPECT_EQ(be32(b, 16), w);
  EXPECT_EQ(be32(b, 20), h);
  EXPECT_EQ(b.substr(b.size() - 8, 4), "IEND");
}

std::vector<fs::path> partial_files(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".partial") out.push_back(e.path());
  return out;
}

std::size_t open_fds() {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator("/proc/self/fd")) ++n;
  return n;
}

class PlotFigure : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("blaberus_plot_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);  // kept for a look when something failed
  }
  static Figure sine_figure() {
    Figure f;
    f.title = "Foot z error";
    f.xlabel = "time (s)";
    f.ylabel = "error (mm)";
    Series s;
    s.label = "front left";
    for (int i = 0; i <= 100; ++i) {
      s.x.push_back(i * 0.1);
      s.y.push_back(std::sin(i * 0.1));
    }
    f.series.push_back(s);
    return f;
  }
  fs::path dir_;
};

TEST_F(PlotFigure, PngHasTheRequestedSize) {
  Figure f = sine_figure();
  f.width_px = 640;
  f.height_px = 480;
  save_figure(f, dir_ / "fig");
  expect_png(dir_ / "fig.png", 640, 480);
  EXPECT_FALSE(fs::exists(dir_ / "fig.svg"));  // PNG only by default
}

TEST_F(PlotFigure, AllFormatsAreCompleteAndLeaveNoPartialFiles) {
  Figure f = sine_figure();
  f.width_px = 800;
  f.height_px = 500;
  save_figure(f, dir_ / "fig", Formats{true, true, true});
  expect_png(dir_ / "fig.png", 800, 500);
  const std::string pdf = slurp(dir_ / "fig.pdf");
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
  EXPECT_NE(pdf.find("MediaBox [ 0 0 800 500 ]"), std::string::npos);  // 1 px = 1 pt
  const std::string svg = slurp(dir_ / "fig.svg");
  EXPECT_NE(svg.find("width=\"800pt\""), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_TRUE(partial_files(dir_).empty());
}

TEST_F(PlotFigure, SvgNamesTitleLabelsAndSeries) {
  Figure f = sine_figure();
  f.title = "Error <x> & \"y\"";
  save_figure(f, dir_ / "fig", Formats{false, true, false});
  const std::string svg = slurp(dir_ / "fig.svg");
  EXPECT_NE(svg.find("<title>Error &lt;x&gt; &amp; &quot;y&quot;</title>"), std::string::npos);
  EXPECT_NE(svg.find("time (s)"), std::string::npos);
  EXPECT_NE(svg.find("error (mm)"), std::string::npos);
  EXPECT_NE(svg.find("front left"), std::string::npos);
  // The metadata sits inside the <svg> element, so the document stays valid.
  EXPECT_LT(svg.find("<svg"), svg.find("<title>"));
}

TEST_F(PlotFigure, ExtensionIsAppendedNotReplaced) {
  save_figure(sine_figure(), dir_ / "run.v2");
  EXPECT_TRUE(fs::exists(dir_ / "run.v2.png"));
}

TEST_F(PlotFigure, HostileDataStillGivesValidFiles) {
  Figure f;
  f.title = "hostile # data";
  Series nan_only;
  nan_only.label = "NaN only";
  nan_only.x = {kNaN, kNaN, kNaN};
  nan_only.y = {1.0, kNaN, 2.0};
  Series constant_x;
  constant_x.label = "constant x";
  constant_x.style = Series::LinePoints;
  constant_x.x = {5.0, 5.0, 5.0};
  constant_x.y = {1.0, 1.0, 1.0};  // one point: degenerate in both axes
  Series extreme;
  extreme.x = {0.0, 1e300, -std::numeric_limits<double>::infinity(), 2.0};
  extreme.y = {0.0, 1.0, 2.0, 1e-300};
  Series empty;
  empty.label = "empty";
  empty.style = Series::Points;
  f.series = {nan_only, constant_x, extreme, empty};
  save_figure(f, dir_ / "hostile", Formats{true, true, true});
  expect_png(dir_ / "hostile.png", 1000, 750);

  Figure only_nan;
  only_nan.series = {nan_only};
  save_figure(only_nan, dir_ / "nan");
  expect_png(dir_ / "nan.png", 1000, 750);

  save_figure(Figure{}, dir_ / "empty");
  expect_png(dir_ / "empty.png", 1000, 750);
  save_figure(MultiFigure{}, dir_ / "empty_multi");
  expect_png(dir_ / "empty_multi.png", 1000, 300);
  EXPECT_TRUE(partial_files(dir_).empty());
}

TEST_F(PlotFigure, MalformedTextIsRepairedNotFatal) {
  Figure f = sine_figure();
  f.title = "bad \xff\xfe bytes";  // PLplot alone aborts on malformed UTF-8
  f.xlabel = "θ (rad) # µm/s² <&>";
  f.series[0].label = "\xc3";
  save_figure(f, dir_ / "text", Formats{true, true, false});
  expect_png(dir_ / "text.png", 1000, 750);
  const std::string svg = slurp(dir_ / "text.svg");
  EXPECT_NE(svg.find("<title>bad \xEF\xBF\xBD\xEF\xBF\xBD bytes</title>"), std::string::npos);
  EXPECT_NE(svg.find("θ (rad) # µm/s² &lt;&amp;&gt;"), std::string::npos);
}

TEST_F(PlotFigure, StackedPanelsShareOnePage) {
  MultiFigure m;
  m.title = "Foot position error";
  m.share_x = true;
  for (const char* axis : {"x", "y", "z"}) {
    Figure p = sine_figure();
    p.title.clear();
    p.ylabel = std::string(axis) + " error (mm)";
    m.panels.push_back(p);
  }
  save_figure(m, dir_ / "xyz", Formats{true, true, false});
  expect_png(dir_ / "xyz.png", 1000, 960);  // 3 x 300 px + 60 px for the title
  const std::string svg = slurp(dir_ / "xyz.svg");
  EXPECT_NE(svg.find("<title>Foot position error</title>"), std::string::npos);
  EXPECT_NE(svg.find("Panel 3: x: time (s); y: z error (mm)"), std::string::npos);
}

TEST_F(PlotFigure, MissingFolderIsARunErrorNotAnExit) {
  const fs::path stem = dir_ / "no" / "such" / "folder" / "fig";
  try {
    save_figure(sine_figure(), stem, Formats{true, true, true});
    FAIL() << "expected RunError";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("no/such/folder"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "no"));
  // The process, and PLplot, are still fine.
  save_figure(sine_figure(), dir_ / "after");
  expect_png(dir_ / "after.png", 1000, 750);
}

TEST_F(PlotFigure, MalformedFiguresAreInputErrorsBeforeAnyOutput) {
  Figure mismatch = sine_figure();
  mismatch.series[0].y.pop_back();
  EXPECT_THROW(save_figure(mismatch, dir_ / "a"), InputError);

  Figure limits = sine_figure();
  limits.xlim = std::pair{1.0, 1.0};
  EXPECT_THROW(save_figure(limits, dir_ / "b"), InputError);
  limits.xlim = std::pair{kNaN, 1.0};
  EXPECT_THROW(save_figure(limits, dir_ / "b"), InputError);

  Figure tiny = sine_figure();
  tiny.width_px = 10;
  EXPECT_THROW(save_figure(tiny, dir_ / "c"), InputError);
  EXPECT_THROW(save_figure(mismatch, dir_ / "d", Formats{false, false, false}), InputError);
  EXPECT_NO_THROW(save_figure(sine_figure(), dir_ / "d", Formats{false, false, false}));
  EXPECT_THROW(save_figure(sine_figure(), ""), InputError);
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(PlotFigure, FailedRenderKeepsThePreviousFileAndLeaksNoFile) {
  const fs::path path = dir_ / "keep.png";
  { std::ofstream(path) << "previous"; }
  auto noop = [](plstream&) {};
  auto boom = [](plstream&) { throw std::runtime_error("boom"); };
  const std::size_t fds = open_fds();
  // Failing after plinit (PLplot closes the file) and before it (we must).
  EXPECT_THROW(detail::render_to_file(detail::FileKind::png, path, 200, 100, noop, boom),
               std::runtime_error);
  EXPECT_THROW(detail::render_to_file(detail::FileKind::png, path, 200, 100, boom, noop),
               std::runtime_error);
  EXPECT_EQ(open_fds(), fds);
  EXPECT_EQ(slurp(path), "previous");
  EXPECT_TRUE(partial_files(dir_).empty());
}

TEST_F(PlotFigure, PlplotExitBecomesRunError) {
  // PLplot's fatal-error path (plexit), which would otherwise call exit(). It lives in the
  // C library, which the C++ binding loads but the build does not link directly.
  using ExitFn = void (*)(const char*);
  auto plexit_fn = reinterpret_cast<ExitFn>(dlsym(RTLD_DEFAULT, "plexit"));
  if (!plexit_fn) GTEST_SKIP() << "plexit not found in the loaded PLplot";
  const fs::path path = dir_ / "exit.png";
  const std::size_t fds = open_fds();
  try {
    detail::render_to_file(
        detail::FileKind::png, path, 200, 100, [](plstream&) {},
        [&](plstream&) { plexit_fn("simulated fatal error"); });
    FAIL() << "expected RunError";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("simulated fatal error"), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(partial_files(dir_).empty());
  EXPECT_EQ(open_fds(), fds);               // the abandoned stream's file is closed
  save_figure(sine_figure(), dir_ / "after");  // later figures still work
  expect_png(dir_ / "after.png", 1000, 750);
}

TEST_F(PlotFigure, PlplotAbortBecomesRunError) {
  const fs::path path = dir_ / "abort.png";
  try {
    detail::render_to_file(
        detail::FileKind::png, path, 200, 100, [](plstream&) {},
        [](plstream& pl) { pl.vpor(0.8, 0.2, 0.0, 1.0); });  // invalid
    FAIL() << "expected RunError";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("plvpor"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(partial_files(dir_).empty());
}

TEST_F(PlotFigure, UnknownDeviceIsARunErrorWithoutPrompting) {
  try {
    detail::require_device("nosuchcairo");
    FAIL() << "expected RunError";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("install plplot-driver-cairo"), std::string::npos);
  }
  for (const char* d : {"pngcairo", "svgcairo", "pdfcairo"})
    EXPECT_NO_THROW(detail::require_device(d));
}

TEST_F(PlotFigure, NestedRenderIsRefusedNotDeadlocked) {
  const fs::path path = dir_ / "outer.png";
  auto noop = [](plstream&) {};
  EXPECT_THROW(detail::render_to_file(detail::FileKind::png, path, 200, 100, noop,
                                      [&](plstream&) {
                                        detail::render_to_file(detail::FileKind::png,
                                                               dir_ / "inner.png", 200, 100, noop,
                                                               noop);
                                      }),
               RunError);
  EXPECT_FALSE(fs::exists(dir_ / "inner.png"));
}

TEST_F(PlotFigure, ConcurrentSavesAreSerialisedAndAllComplete) {
  std::vector<std::thread> threads;
  std::vector<std::string> errors(4);
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      try {
        for (int k = 0; k < 3; ++k) {
          Figure f = sine_figure();
          f.width_px = 300 + 10 * t;
          f.height_px = 200 + k;
          save_figure(f, dir_ / ("t" + std::to_string(t) + "_" + std::to_string(k)));
        }
      } catch (const std::exception& e) {
        errors[static_cast<std::size_t>(t)] = e.what();
      }
    });
  }
  for (auto& th : threads) th.join();
  for (int t = 0; t < 4; ++t) {
    EXPECT_EQ(errors[static_cast<std::size_t>(t)], "");
    for (int k = 0; k < 3; ++k)
      expect_png(dir_ / ("t" + std::to_string(t) + "_" + std::to_string(k) + ".png"),
                 static_cast<std::uint32_t>(300 + 10 * t), static_cast<std::uint32_t>(200 + k));
  }
}

TEST(PlotFileCheck, TruncatedFilesAreRejected) {
  using detail::FileKind;
  using detail::looks_complete;
  EXPECT_FALSE(looks_complete(FileKind::png, ""));
  EXPECT_FALSE(looks_complete(FileKind::png, std::string("\x89PNG\r\n\x1a\n", 8) + "garbage"));
  EXPECT_TRUE(looks_complete(FileKind::pdf, "%PDF-1.5\n...\n%%EOF\n"));
  EXPECT_FALSE(looks_complete(FileKind::pdf, "%PDF-1.5\n... cut off"));
  EXPECT_TRUE(looks_complete(FileKind::svg, "<?xml version=\"1.0\"?>\n<svg></svg>\n"));
  EXPECT_FALSE(looks_complete(FileKind::svg, "<?xml version=\"1.0\"?>\n<svg><g>"));
}

}  // namespace
}  // namespace blaberus::plot
