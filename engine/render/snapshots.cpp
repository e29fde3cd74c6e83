#include "render/snapshots.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "common/errors.h"
#include "common/text.h"
#include "render/video.h"

namespace blaberus::render {
namespace {

constexpr std::size_t kMaxSheetFrames = 48;

bool known_view(const std::string& v, const dsl::RenderConfig& cfg) {
  ViewPreset p{};
  return parse_view_preset(v, p) || cfg.cameras.count(v) > 0;
}

Image thumbnail(const Image& img) {
  int n = 1;
  while (img.width / (n + 1) >= 240 && img.width % (n + 1) == 0 && img.height % (n + 1) == 0) ++n;
  return downsample(img, n);
}

}  // namespace

void validate_render(const dsl::RenderConfig& cfg, double start, double end, const dsl::SourceMap& sources, const std::string& key,
                     const std::string& file) {
  std::vector<Diagnostic> diags;
  auto loc = [&](const std::string& k) {
    auto it = sources.find(k);
    return it != sources.end() ? it->second : SourceLoc{file, 0, 0};
  };
  // A command-line option (--view) is its own location; it has no key path under it.
  const bool option = key.rfind("--", 0) == 0;
  const std::string views_key = option ? std::string{} : key + ".views";
  std::vector<std::string> names{"iso", "side", "top", "front", "follow"};
  for (const auto& [n, c] : cfg.cameras) names.push_back(n);
  if (cfg.views.empty()) diags.push_back({loc(key + ".views"), views_key, "no views to render", "e.g. views: [iso, side]"});
  for (std::size_t i = 0; i < cfg.views.size(); ++i) {
    if (known_view(cfg.views[i], cfg)) continue;
    const std::string near = closest_match(cfg.views[i], names);
    const std::string all = option ? "views are iso, side, top, front and follow" : "views are iso, side, top, front, follow or a camera named under cameras";
    diags.push_back({loc(fmt::format("{}.views[{}]", key, i)), views_key, "unknown view '" + cfg.views[i] + "'",
                     near.empty() ? all : "did you mean '" + near + "'?"});
  }
  for (std::size_t i = 0; i < cfg.at.size(); ++i) {
    const double t = cfg.at[i].si;
    if (t < start - 1e-9 || t > end + 1e-9)
      diags.push_back({loc(fmt::format("{}.at[{}]", key, i)), key + ".at",
                       fmt::format("time {:g} s is outside the motion, which runs from {:g} s to {:g} s", t, start, end), ""});
  }
  if (cfg.every && end > start && (end - start) / cfg.every->si > 10000)
    diags.push_back({loc(key + ".every"), key + ".every", fmt::format("{:g} s would make more than 10000 frames", cfg.every->si),
                     "use a longer interval"});
  for (const auto& [n, c] : cfg.cameras) {
    const Eigen::Vector3d e(c.eye[0].si, c.eye[1].si, c.eye[2].si), t(c.target[0].si, c.target[1].si, c.target[2].si);
    if ((e - t).norm() < 1e-6)
      diags.push_back({loc(key + ".cameras." + n), key + ".cameras." + n, "camera eye and target are the same point", ""});
  }
  if (!diags.empty()) throw InputError(std::move(diags));
}

FrameTimes frame_times(const dsl::RenderConfig& cfg, double start, double end) {
  FrameTimes ft;
  for (const auto& t : cfg.at) ft.at.push_back(t.si);
  if (cfg.every) {
    const double dt = cfg.every->si;
    const auto n = static_cast<long>(std::floor((end - start) / dt + 1e-9));
    for (long i = 0; i <= n; ++i) ft.sequence.push_back(start + static_cast<double>(i) * dt);
  }
  if (ft.at.empty() && ft.sequence.empty()) ft.at.push_back(start);
  return ft;
}

Camera view_camera(const std::string& view, const dsl::RenderConfig& cfg, const Scene& scene, double aspect) {
  ViewPreset p{};
  // follow frames the robot alone: its traces would pull the camera off the body.
  if (parse_view_preset(view, p)) return preset_camera(p, p == ViewPreset::Follow ? scene.robot.bounds : scene.frame_box(), aspect);
  auto it = cfg.cameras.find(view);
  if (it == cfg.cameras.end())
    throw InputError(SourceLoc{"--view", 0, 0}, "view", "unknown view '" + view + "'", "views are iso, side, top, front, follow or a camera of the render block");
  return free_camera(it->second, scene.frame_box(), aspect);
}

FrameOptions frame_options(const dsl::RenderConfig& cfg) {
  FrameOptions o;
  o.width = cfg.width;
  o.height = cfg.height;
  o.supersample = cfg.supersample;
  o.ground = cfg.ground;
  return o;
}

Image render_frame(Renderer& r, const model::Model& m, const mesh::RobotMeshes& meshes, const Timeline& tl, double t,
                   const std::string& view, const dsl::RenderConfig& cfg) {
  const double step = cfg.every ? std::max(cfg.every->si, 0.005) : std::max((tl.end - tl.start) / 100.0, 0.005);
  const Scene s = scene_at(m, meshes, tl, t, cfg.overlays, step);
  const Camera c = view_camera(view, cfg, s, static_cast<double>(cfg.width) / cfg.height);
  return r.render(s, c, frame_options(cfg));
}

SnapshotFiles render_timeline(const model::Model& m, const mesh::RobotMeshes& meshes, const Timeline& tl, const dsl::RenderConfig& cfg,
                              const std::filesystem::path& out_dir) {
  std::filesystem::create_directories(out_dir);
  SnapshotFiles out;
  Renderer r;
  FrameTimes times = frame_times(cfg, tl.start, tl.end);
  const auto past_end = std::stable_partition(times.at.begin(), times.at.end(), [&](double t) { return t <= tl.end + 1e-9; });
  out.not_drawn.assign(past_end, times.at.end());
  times.at.erase(past_end, times.at.end());
  const auto ffmpeg = cfg.video == dsl::VideoMode::Auto ? find_ffmpeg() : std::filesystem::path{};
  if (!times.sequence.empty() && cfg.video == dsl::VideoMode::Auto && ffmpeg.empty()) out.video_note = "no MP4: ffmpeg is not installed";
  for (const auto& view : cfg.views) {
    std::vector<Image> sheet;
    std::vector<std::string> captions;
    for (double t : times.at) {
      Image img = render_frame(r, m, meshes, tl, t, view, cfg);
      const auto f = out_dir / fmt::format("{}_{:.3f}s.png", view, t);
      write_png(img, f);
      out.frames.push_back(f);
      if (times.sequence.empty()) {
        sheet.push_back(thumbnail(img));
        captions.push_back(fmt::format("{} t = {:.3f} s", view, t));
      }
    }
    const std::size_t keep_every = std::max<std::size_t>(1, (times.sequence.size() + kMaxSheetFrames - 1) / kMaxSheetFrames);
    // The sequence's frames go to ffmpeg as they are drawn; a failed video is a note, not a failed run.
    std::unique_ptr<VideoEncoder> video;
    auto video_failed = [&](const RunError& e) {
      out.video_note = e.what();
      video.reset();
    };
    for (std::size_t i = 0; i < times.sequence.size(); ++i) {
      const double t = times.sequence[i];
      Image img = render_frame(r, m, meshes, tl, t, view, cfg);
      const auto f = out_dir / fmt::format("seq_{}_{:04d}.png", view, i);
      write_png(img, f);
      out.frames.push_back(f);
      try {
        if (i == 0 && !ffmpeg.empty()) video = std::make_unique<VideoEncoder>(out_dir / (view + ".mp4"), img.width, img.height, cfg.video_fps);
        if (video) video->add(img);
      } catch (const RunError& e) {
        video_failed(e);
      }
      if (i % keep_every == 0) {
        sheet.push_back(thumbnail(img));
        captions.push_back(fmt::format("t = {:.3f} s", t));
      }
    }
    if (cfg.contact_sheet && !sheet.empty()) {
      const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(sheet.size()))));
      const auto f = out_dir / ("contact_sheet_" + view + ".png");
      write_png(contact_sheet(sheet, captions, cols), f);
      out.contact_sheets.push_back(f);
    }
    if (video) {
      try {
        video->finish();
        out.videos.push_back(video->file());
      } catch (const RunError& e) {
        video_failed(e);
      }
    }
  }
  return out;
}

}  // namespace blaberus::render
