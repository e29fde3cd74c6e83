#pragma once
// A motion (a finished run's recorded timeline) as an MP4: frames at a steady step of simulated
// time, a camera that holds still over the whole clip (or follows the body), a time stamp
// drawn into each frame, and the frames streamed to a VideoEncoder. `blaberus render RUN
// --video` calls it.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "dsl/render_config.h"
#include "mesh/robot_meshes.h"
#include "model/model.h"
#include "render/robot_pose.h"

namespace blaberus::render {

struct VideoOptions {
  double from = 0.0, to = 0.0;  // [s] the part of the motion shown
  double fps = 30.0;            // frames per second of video
  double speed = 1.0;           // simulated seconds per second of video (0.5: half speed)
  std::string view = "iso";     // a preset (iso, side, top, front, follow) or a camera of cfg
  bool timestamp = true;        // "t = 3.20 s" in the top-left corner
};

// More frames than this is refused (a mistyped --speed or --fps, not a video).
inline constexpr std::size_t kMaxVideoFrames = 100000;

// The frames' times: from, from + speed / fps, ... while not past `to`. The video lasts
// frames / fps, about (to - from) / speed.
std::vector<double> video_frame_times(const VideoOptions& o);

// The stamp of a frame: "t = 3.20 s", with the playback speed when it is not real time
// ("t = 3.20 s (0.5x)").
std::string time_stamp(double t, double speed);

struct VideoResult {
  std::size_t frames = 0;
  double seconds = 0.0;  // of video
};

// Draws the frames and writes `file` (atomically; RunError and no file when ffmpeg is missing
// or fails). The preset views are fitted once to everything the robot covers over the clip
// (with its foot traces), so the camera does not move or zoom; `follow` is fitted once to the
// robot about its body and moves with the body over the ground. `progress(done, total)` is
// called after each frame.
VideoResult write_video(const model::Model& m, const mesh::RobotMeshes& meshes, const Timeline& tl, const dsl::RenderConfig& cfg,
                        const VideoOptions& o, const std::filesystem::path& file,
                        const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace blaberus::render
