#include "render/run_video.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "common/errors.h"
#include "render/camera.h"
#include "render/gl_renderer.h"
#include "render/scene.h"
#include "render/snapshots.h"
#include "render/video.h"

namespace blaberus::render {

std::vector<double> video_frame_times(const VideoOptions& o) {
  std::vector<double> times;
  if (!(o.fps > 0) || !(o.speed > 0) || !(o.to >= o.from)) return times;
  const double dt = o.speed / o.fps;
  // The same rounding as a render block's `every` sequence: a frame that lands on `to` is kept.
  const double n = std::floor((o.to - o.from) / dt + 1e-9);
  if (n + 1 > static_cast<double>(kMaxVideoFrames)) return times;
  for (long i = 0; i <= static_cast<long>(n); ++i) times.push_back(o.from + static_cast<double>(i) * dt);
  return times;
}

std::string time_stamp(double t, double speed) {
  std::string s = fmt::format("t = {:.2f} s", t);
  if (std::abs(speed - 1.0) > 1e-12) s += fmt::format(" ({:g}x)", speed);
  return s;
}

namespace {

// Where the robot is in each frame: what the camera is fitted to.
struct Coverage {
  std::vector<Eigen::Vector3d> body;     // body origin per frame, on the ground plane (z = 0)
  Eigen::AlignedBox3d all;               // every frame's robot, and the foot traces
  Eigen::AlignedBox3d about_body;        // every frame's robot, moved so its body is at x = y = 0
};

Coverage coverage(const model::Model& m, const mesh::RobotMeshes& meshes, const Timeline& tl, const std::vector<double>& times,
                  double contact_height, FootTraces& traces) {
  Coverage c;
  for (double t : times) {
    const PlacedRobot p = place_robot(m, meshes, tl.pose(t), contact_height);
    const Eigen::Vector3d b(p.body.translation().x(), p.body.translation().y(), 0.0);
    c.body.push_back(b);
    c.all.extend(p.bounds);
    c.about_body.extend(Eigen::AlignedBox3d(p.bounds.min() - b, p.bounds.max() - b));
    if (t == times.back())
      for (const auto& leg : traces.until(t, p))
        for (const auto& q : leg) c.all.extend(q);
  }
  return c;
}

}  // namespace

VideoResult write_video(const model::Model& m, const mesh::RobotMeshes& meshes, const Timeline& tl, const dsl::RenderConfig& cfg,
                        const VideoOptions& o, const std::filesystem::path& file,
                        const std::function<void(std::size_t, std::size_t)>& progress) {
  const auto times = video_frame_times(o);
  if (times.empty()) throw InputError(fmt::format("no video frames from {:g} s to {:g} s at {:g} fps and speed {:g}", o.from, o.to, o.fps, o.speed));
  // ffmpeg first: a missing one fails before any frame is drawn.
  VideoEncoder video(file, cfg.width, cfg.height, o.fps);
  dsl::OverlayConfig ov = cfg.overlays;
  ov.time_label = false;  // the video's own stamp below
  // Traces sampled at the frames' step, so they grow smoothly; shared by every frame.
  FootTraces traces(m, meshes, tl, std::max(o.speed / o.fps, 0.005), ov.contact_height.si);
  const Coverage cov = coverage(m, meshes, tl, times, ov.contact_height.si, traces);
  const double aspect = static_cast<double>(cfg.width) / cfg.height;
  ViewPreset preset{};
  const bool is_preset = parse_view_preset(o.view, preset);
  const bool follow = is_preset && preset == ViewPreset::Follow;
  Camera still;
  if (!follow) {
    if (is_preset) still = preset_camera(preset, cov.all, aspect);
    else if (auto it = cfg.cameras.find(o.view); it != cfg.cameras.end()) still = free_camera(it->second, cov.all, aspect);
    else throw InputError(SourceLoc{"--view", 0, 0}, "--view", "unknown view '" + o.view + "'", "views are iso, side, top, front and follow");
  }
  Renderer r;
  const FrameOptions fo = frame_options(cfg);
  for (std::size_t i = 0; i < times.size(); ++i) {
    Scene s = scene_at(m, meshes, tl, times[i], ov, traces);
    Camera c = still;
    if (follow) {
      const Eigen::AlignedBox3d box(cov.about_body.min() + cov.body[i], cov.about_body.max() + cov.body[i]);
      c = preset_camera(ViewPreset::Follow, box, aspect);
    } else {
      s.ground_box = cov.all;  // the ground stays as large as the view over the whole clip
    }
    if (o.timestamp) s.overlays.label = time_stamp(times[i], o.speed);
    video.add(r.render(s, c, fo));
    if (progress) progress(i + 1, times.size());
  }
  video.finish();
  return {times.size(), static_cast<double>(times.size()) / o.fps};
}

}  // namespace blaberus::render
