#pragma once
// Rendering a motion: the frames a `render:` block asks for (single times and sequences, per
// view), a contact sheet per view, and an MP4 per sequence when ffmpeg is installed. Any task
// calls render_timeline with its model, a pose per time and the scenario's render config.
#include <filesystem>
#include <string>
#include <vector>

#include "dsl/render_config.h"
#include "mesh/robot_meshes.h"
#include "model/model.h"
#include "render/camera.h"
#include "render/gl_renderer.h"
#include "render/robot_pose.h"
#include "render/video.h"

namespace blaberus::render {

struct SnapshotFiles {
  std::vector<std::filesystem::path> frames;          // absolute paths
  std::vector<std::filesystem::path> contact_sheets;
  std::vector<std::filesystem::path> videos;
  std::string video_note;                             // why there is no video, if there is none
  std::vector<double> not_drawn;  // `at` times after the end of the motion (a run that stopped early) [s]
};

// Checks a render block: views known (presets or cameras), times inside [start, end]. The
// problems as one InputError, with locations from `sources` under `key` ("render").
void validate_render(const dsl::RenderConfig& cfg, double start, double end, const dsl::SourceMap& sources,
                     const std::string& key, const std::string& file);

// The times a render block asks for: `at` in order, then the `every` sequence over [start, end].
struct FrameTimes {
  std::vector<double> at;
  std::vector<double> sequence;
};
FrameTimes frame_times(const dsl::RenderConfig& cfg, double start, double end);

// The camera of a view name for a scene (presets fit the scene's robot and traces).
Camera view_camera(const std::string& view, const dsl::RenderConfig& cfg, const Scene& scene, double aspect);

FrameOptions frame_options(const dsl::RenderConfig& cfg);

// One frame of a timeline at time t from a view.
Image render_frame(Renderer& r, const model::Model& m, const mesh::RobotMeshes& meshes, const Timeline& tl, double t,
                   const std::string& view, const dsl::RenderConfig& cfg);

// Writes <view>_<t>s.png for each `at` time, seq_<view>_<nnnn>.png for the sequence,
// contact_sheet_<view>.png and <view>.mp4 into out_dir (created). An `at` time past the
// timeline's end (a run that stopped early) is not drawn but listed in not_drawn: a frame is
// never labelled with a time the motion did not reach.
SnapshotFiles render_timeline(const model::Model& m, const mesh::RobotMeshes& meshes, const Timeline& tl,
                              const dsl::RenderConfig& cfg, const std::filesystem::path& out_dir);

}  // namespace blaberus::render
