// Videos of a motion: the frames' times for a rate, a speed and a span; the time stamp's text;
// foot traces shared between frames are the traces each frame makes on its own; the follow view
// keeps the body at the same pixel wherever it is; the encoder writes an MP4 only when it is
// finished (abandoned or without ffmpeg: no file, no .partial).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "common/errors.h"
#include "render/run_video.h"
#include "render/scene.h"
#include "render/snapshots.h"
#include "render/video.h"
#include "render_test_robot.h"
#include "test_support.h"

namespace blaberus {
namespace {

const test::RenderRobot& robot() { return test::render_robot(); }

// The standing pose, its body walking 0.5 m/s along x with every joint swinging by `swing`
// [rad]: feet that move.
render::Timeline walking(double swing = 0.2) {
  render::Timeline tl;
  tl.start = 0.0;
  tl.end = 2.0;
  const auto p0 = robot().standing;
  tl.pose = [p0, swing](double t) {
    auto p = p0;
    p.rest_on_ground = false;
    p.body.translation() = Eigen::Vector3d(0.5 * t, 0.0, 0.2);
    for (auto& leg : p.q)
      for (auto& q : leg) q += swing * std::sin(3.0 * t);
    return p;
  };
  return tl;
}

TEST(VideoFrameTimes, RateSpeedAndSpan) {
  render::VideoOptions o;
  o.from = 0.0;
  o.to = 1.99;  // a 2 s run logged at 100 Hz
  o.fps = 10;
  auto t = render::video_frame_times(o);
  ASSERT_EQ(t.size(), 20u);
  EXPECT_DOUBLE_EQ(t.front(), 0.0);
  EXPECT_NEAR(t.back(), 1.9, 1e-12);
  o.to = 2.0;  // a frame that lands on the end is kept
  EXPECT_EQ(render::video_frame_times(o).size(), 21u);
  o = {};
  o.from = 0.5;
  o.to = 1.5;
  o.fps = 10;
  o.speed = 0.5;  // half speed: frames 0.05 s of the motion apart, 2 s of video
  t = render::video_frame_times(o);
  ASSERT_EQ(t.size(), 21u);
  EXPECT_NEAR(t[1] - t[0], 0.05, 1e-12);
  EXPECT_NEAR(t.back(), 1.5, 1e-9);
  o.speed = 1e-6;  // more than kMaxVideoFrames: none
  EXPECT_TRUE(render::video_frame_times(o).empty());
  o.speed = 1;
  o.to = 0.4;  // before `from`
  EXPECT_TRUE(render::video_frame_times(o).empty());
}

TEST(VideoFrameTimes, TimeStamp) {
  EXPECT_EQ(render::time_stamp(3.2, 1.0), "t = 3.20 s");
  EXPECT_EQ(render::time_stamp(0.0, 0.5), "t = 0.00 s (0.5x)");
  EXPECT_EQ(render::time_stamp(12.345, 4.0), "t = 12.35 s (4x)");
}

TEST(FootTraces, SharedSamplesAreEachFramesOwn) {
  const auto tl = walking();
  const dsl::OverlayConfig ov;
  render::FootTraces shared(robot().model, robot().meshes, tl, 0.05, ov.contact_height.si);
  for (double t : {0.3, 0.1, 1.05, 1.0, 2.0, 0.0}) {
    const auto own = render::scene_at(robot().model, robot().meshes, tl, t, ov, 0.05);
    const auto reused = render::scene_at(robot().model, robot().meshes, tl, t, ov, shared);
    ASSERT_EQ(own.overlays.traces.size(), reused.overlays.traces.size()) << t;
    for (std::size_t l = 0; l < own.overlays.traces.size(); ++l) {
      ASSERT_EQ(own.overlays.traces[l].size(), reused.overlays.traces[l].size()) << t;
      for (std::size_t i = 0; i < own.overlays.traces[l].size(); ++i)
        EXPECT_EQ(own.overlays.traces[l][i], reused.overlays.traces[l][i]) << "t " << t << " leg " << l << " point " << i;
    }
  }
  // 1 s at 0.05 s: samples 0 .. 0.95 and the frame's own feet.
  const auto s = render::scene_at(robot().model, robot().meshes, tl, 1.0, ov, shared);
  EXPECT_EQ(s.overlays.traces.front().size(), 21u);
  EXPECT_EQ(s.overlays.traces.front().back(), s.robot.feet.front());
}

TEST(FollowView, KeepsTheBodyWhereItWas) {
  const auto tl = walking(0.0);  // the body alone moves: the robot's box moves with it
  dsl::RenderConfig cfg;
  cfg.width = 320;
  cfg.height = 240;
  Eigen::Vector2d first;
  for (double t : {0.0, 1.0, 2.0}) {
    const auto s = render::scene_at(robot().model, robot().meshes, tl, t, cfg.overlays, 0.05);
    const auto c = render::view_camera("follow", cfg, s, 320.0 / 240.0);
    const Eigen::Vector2d px = c.project(s.robot.body.translation(), 320, 240);
    if (t == 0.0) first = px;
    EXPECT_NEAR(px.x(), first.x(), 2.0) << t;
    EXPECT_NEAR(px.y(), first.y(), 2.0) << t;
    // The iso preset frames the traces too: the walked metre pulls the body off its pixel.
    const auto iso = render::view_camera("iso", cfg, s, 320.0 / 240.0);
    if (t == 2.0) EXPECT_GT((iso.project(s.robot.body.translation(), 320, 240) - first).norm(), 20.0);
  }
}

TEST(VideoEncoder, WritesOnlyWhenFinished) {
  const auto dir = test::fresh_temp_dir("video");
  std::filesystem::create_directories(dir);
  ASSERT_FALSE(render::find_ffmpeg().empty()) << "ffmpeg is a package the project installs";
  const render::Image a(64, 48, {200, 30, 30}), b(64, 48, {30, 30, 200});
  {
    render::VideoEncoder v(dir / "ok.mp4", 64, 48, 10);
    for (int i = 0; i < 5; ++i) v.add(i % 2 ? a : b);
    EXPECT_FALSE(std::filesystem::exists(dir / "ok.mp4"));  // ffmpeg writes ok.mp4.partial
    v.finish();
    EXPECT_EQ(v.frames(), 5u);
  }
  EXPECT_GT(std::filesystem::file_size(dir / "ok.mp4"), 0u);
  EXPECT_FALSE(std::filesystem::exists(dir / "ok.mp4.partial"));
  {
    render::VideoEncoder v(dir / "abandoned.mp4", 64, 48, 10);
    v.add(a);
    EXPECT_THROW(v.add(render::Image(32, 32)), RunError);  // a frame of another size
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "abandoned.mp4"));
  EXPECT_FALSE(std::filesystem::exists(dir / "abandoned.mp4.partial"));
  const std::string path = std::getenv("PATH");
  ::setenv("PATH", "/nonexistent", 1);
  EXPECT_THROW(render::VideoEncoder(dir / "none.mp4", 64, 48, 10), RunError);
  ::setenv("PATH", path.c_str(), 1);
  EXPECT_FALSE(std::filesystem::exists(dir / "none.mp4.partial"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace blaberus
