#pragma once
// Rendering settings: a scenario's `render:` block (snapshots of a run under snapshots/) and the
// pose files `blaberus render --pose` reads. Defaults are the documented ones (README).
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dsl/archive.h"
#include "dsl/robot_config.h"

namespace blaberus::dsl {

enum class Projection { Orthographic, Perspective };
template <>
struct EnumNames<Projection> {
  static constexpr std::array names{std::pair{Projection::Orthographic, "orthographic"}, std::pair{Projection::Perspective, "perspective"}};
};

enum class VideoMode { Auto, Off };
template <>
struct EnumNames<VideoMode> {
  static constexpr std::array names{std::pair{VideoMode::Auto, "auto"}, std::pair{VideoMode::Off, "off"}};
};

// A free camera in the world frame (the ground frame: x forward, y left, z up, origin on the
// ground under the body origin at the start).
struct CameraConfig {
  Vec3L eye{};
  Vec3L target{};
  std::array<double, 3> up{0.0, 0.0, 1.0};
  Projection projection = Projection::Perspective;
  Angle fov = degrees(35);
  std::optional<Length> view_height;  // orthographic: height of the visible area
  template <class A>
  void visit(A& a) {
    a.field("eye", eye, "camera position", {.required = true, .min = "-100 m", .max = "100 m"});
    a.field("target", target, "point the camera looks at", {.required = true, .min = "-100 m", .max = "100 m"});
    a.field("up", up, "direction that is up in the image");
    a.field("projection", projection, "perspective | orthographic");
    a.field("fov", fov, "vertical field of view (perspective)", {.min = "1 deg", .max = "170 deg"});
    a.field("view_height", view_height, "height of the visible area (orthographic); default: fits the robot", {.min = "1 mm", .max = "100 m"});
  }
};

struct OverlayConfig {
  bool foot_traces = true;
  bool contact_markers = true;
  bool support_polygon = true;
  bool time_label = true;
  Length contact_height = inches(0.25);
  template <class A>
  void visit(A& a) {
    a.field("foot_traces", foot_traces, "draw each foot's path up to the frame's time");
    a.field("contact_markers", contact_markers, "mark feet on the ground");
    a.field("support_polygon", support_polygon, "draw the convex hull of the feet on the ground");
    a.field("time_label", time_label, "write the time into the image");
    a.field("contact_height", contact_height,
            "a foot this close to the ground counts as in contact (when the run records no leg.<LEG>.contact)", {.min = "0 m", .max = "1 m"});
  }
};

struct GroundConfig {
  bool show = true;
  Length grid = inches(1);
  int major_every = 12;
  Length extent = inches(36);
  template <class A>
  void visit(A& a) {
    a.field("show", show, "draw the ground plane");
    a.field("grid", grid, "spacing of the grid lines", {.min = "1 mm", .max = "10 m"});
    a.field("major_every", major_every, "every n-th grid line is drawn darker (12: one foot)", {.min = "1", .max = "1000"});
    a.field("extent", extent, "half-width of the ground square around the robot (at least 1.5 robot diagonals)", {.min = "1 cm", .max = "1000 m"});
  }
};

struct RenderConfig {
  std::vector<Time> at;
  std::optional<Time> every;
  std::vector<std::string> views{"iso"};
  std::map<std::string, CameraConfig> cameras;
  int width = 800;
  int height = 600;
  int supersample = 2;
  OverlayConfig overlays;
  GroundConfig ground;
  bool contact_sheet = true;
  VideoMode video = VideoMode::Auto;
  int video_fps = 20;
  template <class A>
  void visit(A& a) {
    a.field("at", at, "times of single snapshots, e.g. [0.6 s, 1.2 s]", {.min = "0 s", .max = "100000 s"});
    a.field("every", every, "an image sequence: one frame per this interval", {.min = "1 ms", .max = "10000 s"});
    a.field("views", views, "cameras: iso | side | top | front, or a name from cameras");
    a.field("cameras", cameras, "free cameras by name");
    a.field("width", width, "image width in pixels", {.min = "16", .max = "8192"});
    a.field("height", height, "image height in pixels", {.min = "16", .max = "8192"});
    a.field("supersample", supersample, "anti-aliasing: render n times larger and average n x n pixels", {.min = "1", .max = "4"});
    a.field("overlays", overlays, "what is drawn over the robot");
    a.field("ground", ground, "the ground plane and its grid");
    a.field("contact_sheet", contact_sheet, "also write a grid of all frames (contact_sheet_<view>.png)");
    a.field("video", video, "auto: an MP4 of each sequence when ffmpeg is installed | off");
    a.field("video_fps", video_fps, "frames per second of the MP4", {.min = "1", .max = "120"});
  }
};

}  // namespace blaberus::dsl
