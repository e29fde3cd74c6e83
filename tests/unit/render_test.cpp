// The OSMesa renderer: a known pose drawn small and checked against the kinematics (every
// joint point lands on robot pixels, the silhouette's box is the projected points' box plus the
// tube radius), background and ground colours, overlays where they belong, supersampling, and
// a golden image compared with a tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>

#include "common/errors.h"
#include "kinematics/forward.h"
#include "mesh/robot_meshes.h"
#include "render/gl_renderer.h"
#include "render/snapshots.h"
#include "render_test_robot.h"
#include "test_support.h"

namespace blaberus {
namespace {

constexpr double kIn = 0.0254;

const test::RenderRobot& robot() { return test::render_robot(); }

render::Timeline still(const render::RobotPose& p) {
  render::Timeline tl;
  tl.pose = [p](double) { return p; };
  return tl;
}

struct Frame {
  render::Scene scene;
  render::Camera camera;
  render::Image image;
};

Frame draw(const render::Timeline& tl, double t, const dsl::RenderConfig& cfg, const std::string& view) {
  Frame f;
  f.scene = render::scene_at(robot().model, robot().meshes, tl, t, cfg.overlays, 0.02);
  f.camera = render::view_camera(view, cfg, f.scene, static_cast<double>(cfg.width) / cfg.height);
  render::Renderer r;
  f.image = r.render(f.scene, f.camera, render::frame_options(cfg));
  return f;
}

dsl::RenderConfig small(int w, int h, int ss, bool ground, bool overlays) {
  dsl::RenderConfig c;
  c.width = w;
  c.height = h;
  c.supersample = ss;
  c.ground.show = ground;
  if (!overlays) c.overlays = {false, false, false, false, c.overlays.contact_height};
  return c;
}

bool near(const render::Rgb& a, const render::Rgb& b, int tol) {
  for (int i = 0; i < 3; ++i)
    if (std::abs(int{a[static_cast<std::size_t>(i)]} - int{b[static_cast<std::size_t>(i)]}) > tol) return false;
  return true;
}

// Every kinematic point of the placed robot: BC, coxa I end, CF, FT and foot of each leg.
std::vector<Eigen::Vector3d> fk_points(const render::PlacedRobot& placed, const render::RobotPose& pose) {
  std::vector<Eigen::Vector3d> pts;
  for (std::size_t l = 0; l < robot().model.legs.size(); ++l) {
    const auto p = kinematics::forward_kinematics(robot().model.legs[l], pose.q[l]);
    for (const auto& b : p.body_frame) pts.push_back(placed.body * b);
  }
  return pts;
}

TEST(Render, SilhouetteMatchesTheProjectedKinematics) {
  const render::Palette pal;
  for (const char* view : {"side", "front", "top"}) {
    const auto f = draw(still(robot().standing), 0, small(240, 160, 1, false, false), view);
    const auto& img = f.image;
    Eigen::AlignedBox2d sil;
    int robot_pixels = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x)
        if (!near(img.rgb(x, y), pal.background, 6)) {
          sil.extend(Eigen::Vector2d(x + 0.5, y + 0.5));
          ++robot_pixels;
        }
    ASSERT_GT(robot_pixels, 200) << view;
    // The body frame ends are model points too (body length from the robot file).
    const auto pts = fk_points(f.scene.robot, robot().standing);
    Eigen::AlignedBox2d expect;
    for (double x : {-0.5 * robot().model.body_length, 0.5 * robot().model.body_length})
      expect.extend(f.camera.project(f.scene.robot.body * Eigen::Vector3d(x, 0, 0), img.width, img.height));
    for (const auto& p : pts) {
      const Eigen::Vector2d px = f.camera.project(p, img.width, img.height);
      expect.extend(px);
      // The joint points are inside segment tubes: robot pixels wherever they land.
      const int x = std::clamp(static_cast<int>(px.x()), 0, img.width - 1), y = std::clamp(static_cast<int>(px.y()), 0, img.height - 1);
      EXPECT_FALSE(near(img.rgb(x, y), pal.background, 6)) << view << " point " << p.transpose() / kIn << " in at " << px.transpose();
    }
    // The silhouette is the points' box widened by at most the thickest mesh (joint knuckles,
    // 0.55 in) plus a pixel; it covers the box itself.
    const double px_per_m = img.height / (2.0 * f.camera.half_height);
    const double margin = 0.6 * kIn * px_per_m + 1.5;
    for (int a = 0; a < 2; ++a) {
      EXPECT_LE(sil.min()(a), expect.min()(a) + 1.0) << view << " axis " << a;
      EXPECT_GE(sil.max()(a), expect.max()(a) - 1.0) << view << " axis " << a;
      EXPECT_GE(sil.min()(a), expect.min()(a) - margin) << view << " axis " << a;
      EXPECT_LE(sil.max()(a), expect.max()(a) + margin) << view << " axis " << a;
    }
  }
}

TEST(Render, BackgroundAboveAndGroundBelow) {
  const render::Palette pal;
  // Side view: the ground is seen edge-on, the sky above the robot is the background.
  const auto side = draw(still(robot().standing), 0, small(160, 120, 1, true, false), "side");
  EXPECT_EQ(side.image.rgb(1, 1), pal.background);
  EXPECT_EQ(side.image.rgb(158, 1), pal.background);
  const auto f = draw(still(robot().standing), 0, small(160, 120, 1, true, false), "iso");
  // The bottom rows show the ground in front of the robot: its colour or its grid lines.
  int ground = 0, total = 0;
  for (int y = 110; y < 120; ++y)
    for (int x = 50; x < 110; ++x, ++total) {
      const auto c = f.image.rgb(x, y);
      if (c == pal.ground || c == pal.grid_minor || c == pal.grid_major) ++ground;
      EXPECT_NE(c, pal.background) << x << "," << y;
    }
  EXPECT_GT(ground, total * 6 / 10);
  // The feet stand on the ground: the lowest robot point is at z = 0.
  EXPECT_NEAR(f.scene.robot.bounds.min().z(), 0.0, 1e-9);
  // Standing: every foot within the contact height.
  for (bool c : f.scene.robot.in_contact) EXPECT_TRUE(c);
}

TEST(Render, ContactMarkersAndSupportPolygonOnTheGround) {
  const render::Palette pal;
  auto cfg = small(400, 300, 1, true, true);
  cfg.overlays.time_label = false;
  cfg.overlays.foot_traces = false;
  const auto with = draw(still(robot().standing), 0, cfg, "top");
  ASSERT_EQ(with.scene.overlays.contacts.size(), 6u);
  ASSERT_EQ(with.scene.overlays.support_polygon.size(), 6u);
  for (const auto& c : with.scene.overlays.contacts) {
    // A ring of marker shows around each foot (marker radius 0.6 in, foot 0.4 in).
    int red = 0;
    for (int k = 0; k < 8; ++k) {
      const double a = k * std::numbers::pi / 4;
      const Eigen::Vector2d px = with.camera.project(c + 0.5 * kIn * Eigen::Vector3d(std::cos(a), std::sin(a), 0), 400, 300);
      red += near(with.image.rgb(static_cast<int>(px.x()), static_cast<int>(px.y())), pal.contact, 12) ? 1 : 0;
    }
    EXPECT_GE(red, 1) << "no contact marker at " << c.transpose();
  }
  // Inside the support polygon, seen through the open body frame, the ground turns green.
  const Eigen::Vector2d px = with.camera.project(Eigen::Vector3d(6.5 * kIn, 0.0, 0.0), 400, 300);
  const auto c = with.image.rgb(static_cast<int>(px.x()), static_cast<int>(px.y()));
  EXPECT_GT(c[1], c[0]) << "support polygon not drawn: " << int{c[0]} << "," << int{c[1]} << "," << int{c[2]};
  cfg.overlays.support_polygon = false;
  cfg.overlays.contact_markers = false;
  const auto without = draw(still(robot().standing), 0, cfg, "top");
  const auto g = without.image.rgb(static_cast<int>(px.x()), static_cast<int>(px.y()));
  EXPECT_LT(g[1], g[0]) << "bare ground is not green";
}

TEST(Render, TimeLabelAndFootTraces) {
  const auto& m = robot().model;
  // RF sweeps its ROM over one second; the other legs stand.
  render::Timeline tl;
  tl.end = 1.0;
  tl.pose = [&m](double t) {
    auto p = robot().standing;
    for (std::size_t j = 0; j < p.q[0].size(); ++j) p.q[0][j] = m.legs[0].rom[j].min + t * (m.legs[0].rom[j].max - m.legs[0].rom[j].min);
    return p;
  };
  auto cfg = small(320, 240, 1, true, false);
  const auto bare = draw(tl, 1.0, cfg, "iso");
  cfg.overlays.time_label = true;
  const auto label = draw(tl, 1.0, cfg, "iso");
  EXPECT_EQ(label.scene.overlays.label, "t = 1.000 s");
  int changed = 0;
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 320; ++x)
      if (bare.image.rgb(x, y) != label.image.rgb(x, y)) {
        ++changed;
        EXPECT_LT(x, 0.4 * 320);
        EXPECT_LT(y, 0.15 * 240);
      }
  EXPECT_GT(changed, 20);
  cfg.overlays.time_label = false;
  cfg.overlays.foot_traces = true;
  const auto traced = draw(tl, 1.0, cfg, "iso");
  ASSERT_EQ(traced.scene.overlays.traces.size(), 6u);
  EXPECT_GE(traced.scene.overlays.traces[0].size(), 50u);
  const auto c = render::leg_colour(0);
  const render::Rgb rf{static_cast<std::uint8_t>(std::lround(c[0] * 255)), static_cast<std::uint8_t>(std::lround(c[1] * 255)),
                       static_cast<std::uint8_t>(std::lround(c[2] * 255))};
  int trace_px = 0;
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 320; ++x) trace_px += near(traced.image.rgb(x, y), rf, 10) && !near(bare.image.rgb(x, y), rf, 10) ? 1 : 0;
  EXPECT_GT(trace_px, 30);
}

TEST(Render, SupersamplingAveragesTheLargerImage) {
  auto cfg = small(120, 90, 2, false, false);  // no ground: its grid lines widen with the factor
  const auto aa = draw(still(robot().standing), 0, cfg, "iso");
  // The same frame drawn twice as large without supersampling, then averaged 2 x 2.
  render::FrameOptions big = render::frame_options(cfg);
  big.width = 240;
  big.height = 180;
  big.supersample = 1;
  render::Renderer r;
  const auto ref = render::downsample(r.render(aa.scene, aa.camera, big), 2);
  const auto d = render::compare(aa.image, ref, 1);
  EXPECT_LE(d.fraction_over, 0.002);
  cfg.supersample = 1;
  const auto plain = draw(still(robot().standing), 0, cfg, "iso");
  EXPECT_GT(render::compare(aa.image, plain.image, 8).fraction_over, 0.01) << "supersampling changed nothing";
}

TEST(Render, GoldenImage) {
  auto cfg = small(160, 120, 2, true, true);
  cfg.overlays.time_label = false;  // fonts differ between machines
  const auto f = draw(still(robot().standing), 0, cfg, "iso");
  const auto golden = std::filesystem::path(BLABERUS_TEST_DATA) / "golden/standing_iso_160x120.png";
  if (std::getenv("BLABERUS_WRITE_GOLDEN")) render::write_png(f.image, golden);
  const auto g = render::read_png(golden);
  const auto d = render::compare(f.image, g, 24);
  EXPECT_LT(d.fraction_over, 0.01) << "max channel difference " << d.max_channel;
  EXPECT_LT(d.mean_abs, 1.5);
  // The golden image is not blank: it must be able to fail.
  EXPECT_GT(render::compare(g, render::Image(160, 120, render::Palette{}.background), 24).fraction_over, 0.5);
}

TEST(Render, PngRoundTrip) {
  render::Image img(7, 5, {10, 20, 30});
  img.at(3, 2)[0] = 200;
  const auto dir = test::fresh_temp_dir("png");
  std::filesystem::create_directories(dir);
  render::write_png(img, dir / "a.png");
  const auto back = render::read_png(dir / "a.png");
  EXPECT_EQ(back.width, 7);
  EXPECT_EQ(back.rgb(3, 2), (render::Rgb{200, 20, 30}));
  EXPECT_EQ(back.rgb(0, 0), (render::Rgb{10, 20, 30}));
  std::filesystem::remove_all(dir);
}

// Iso and top views centre the box; the side-on views (front, side) of a box wider than tall
// stand it low, its bottom 7 % above the lower edge, instead of over a band of empty ground.
TEST(Camera, PresetsFrameTheBox) {
  Eigen::AlignedBox3d box(Eigen::Vector3d(-1, -0.5, 0), Eigen::Vector3d(1, 0.5, 0.4));
  for (auto v : {render::ViewPreset::Iso, render::ViewPreset::Side, render::ViewPreset::Top, render::ViewPreset::Front}) {
    const auto c = render::preset_camera(v, box, 4.0 / 3.0);
    const Eigen::Vector2d p = c.project(box.center(), 400, 300);
    EXPECT_NEAR(p.x(), 200, 1e-6);
    const bool side_on = v == render::ViewPreset::Side || v == render::ViewPreset::Front;
    double lowest = 0;
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector2d q = c.project(box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)), 400, 300);
      EXPECT_GE(q.x(), 0);
      EXPECT_LE(q.x(), 400);
      EXPECT_GE(q.y(), 0);
      EXPECT_LE(q.y(), 300);
      lowest = std::max(lowest, q.y());
    }
    if (side_on) EXPECT_NEAR(lowest, 0.5 * (1 + 0.86) * 300, 1e-6) << "the box stands low";
    else EXPECT_NEAR(p.y(), 150, 1e-6);
  }
  // Side view: forward (+x) is to the right, up is up.
  const auto s = render::preset_camera(render::ViewPreset::Side, box, 1.0);
  EXPECT_GT(s.project(Eigen::Vector3d(1, 0, 0), 100, 100).x(), s.project(Eigen::Vector3d(-1, 0, 0), 100, 100).x());
  EXPECT_LT(s.project(Eigen::Vector3d(0, 0, 0.4), 100, 100).y(), s.project(Eigen::Vector3d(0, 0, 0), 100, 100).y());
}

TEST(RenderConfig, UnknownViewsAndTimesOutsideTheMotionAreInputErrors) {
  dsl::RenderConfig c;
  c.views = {"isso"};
  c.at = {dsl::seconds(2.0)};
  try {
    render::validate_render(c, 0.0, 1.0, {}, "render", "s.yaml");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("unknown view 'isso'"), std::string::npos) << w;
    EXPECT_NE(w.find("did you mean 'iso'"), std::string::npos) << w;
    EXPECT_NE(w.find("outside the motion"), std::string::npos) << w;
  }
  c.views = {"iso"};
  c.at = {};
  c.every = dsl::seconds(0.25);
  const auto t = render::frame_times(c, 0.0, 1.0);
  EXPECT_EQ(t.sequence, (std::vector<double>{0.0, 0.25, 0.5, 0.75, 1.0}));
}

TEST(Pose, FileGivesAnglesByLegTypeAndLegWithTheSignRule) {
  const auto& m = robot().model;
  const auto dir = test::fresh_temp_dir("pose");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "p.yaml") << "schema_version: 1\nlegs:\n  RF: {cf: 20 deg}\n  front: {cf: 10 deg, beta: -40 deg}\n";
  const auto p = render::load_pose(m, dir / "p.yaml");
  const auto& rf = m.leg("RF");
  const auto& lf = m.leg("LF");
  EXPECT_NEAR(p.q[static_cast<std::size_t>(rf.index)][static_cast<std::size_t>(rf.joint_index("cf"))], 20 * std::numbers::pi / 180, 1e-12);
  EXPECT_NEAR(p.q[static_cast<std::size_t>(lf.index)][static_cast<std::size_t>(lf.joint_index("cf"))], -10 * std::numbers::pi / 180, 1e-12);
  EXPECT_NEAR(p.q[static_cast<std::size_t>(lf.index)][static_cast<std::size_t>(lf.joint_index("beta"))], -40 * std::numbers::pi / 180, 1e-12);
  EXPECT_TRUE(p.rest_on_ground);
  std::ofstream(dir / "bad.yaml") << "schema_version: 1\nlegs:\n  RX: {cf: 1 deg}\n  middle: {gamma: 1 deg}\n";
  try {
    (void)render::load_pose(m, dir / "bad.yaml");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("bad.yaml:3"), std::string::npos) << w;
    EXPECT_NE(w.find("'RX'"), std::string::npos) << w;
    EXPECT_NE(w.find("no joint 'gamma'"), std::string::npos) << w;
  }
  std::filesystem::remove_all(dir);
}

TEST(Pose, RecordedRunIsInterpolated) {
  const auto& m = robot().model;
  const auto dir = test::fresh_temp_dir("recorded");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "signals.csv") << "time [s],joint.RF.cf.q [rad],leg.RF.contact [1],body.z [m]\n0,0.1,1,0.2\n1,0.3,0,0.2\n";
  const auto tl = render::recorded_timeline(m, record::SignalTable::read(dir / "signals.csv"));
  EXPECT_EQ(tl.end, 1.0);
  const auto p = tl.pose(0.5);
  EXPECT_NEAR(p.q[0][static_cast<std::size_t>(m.leg("RF").joint_index("cf"))], 0.2, 1e-12);
  EXPECT_EQ(tl.pose(0.25).contact[0], 1);  // contact 0.75
  EXPECT_EQ(p.contact[0], 0);               // 0.5 is not above 0.5
  EXPECT_FALSE(p.rest_on_ground);
  EXPECT_NEAR(p.body.translation().z(), 0.2, 1e-12);
  std::ofstream(dir / "none.csv") << "time [s],x [m]\n0,1\n";
  EXPECT_THROW((void)render::recorded_timeline(m, record::SignalTable::read(dir / "none.csv")), InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace blaberus
