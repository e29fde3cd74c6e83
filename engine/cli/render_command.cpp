// blaberus render: snapshots without running anything. A pose of one or more robot files
// (several side by side), or any moment of a finished run from its recorded signals.
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "cli/cli_values.h"
#include "cli/commands.h"
#include "common/errors.h"
#include "common/progress.h"
#include "dsl/scenario.h"
#include "mesh/robot_meshes.h"
#include "render/image.h"
#include "render/run_robot.h"
#include "render/run_video.h"
#include "render/snapshots.h"

namespace blaberus::cli {
namespace {

struct RenderArgs {
  std::string run;
  std::vector<std::string> robots;
  std::string pose;
  std::string at;
  std::string view = "iso";
  std::string out;
  int width = 800, height = 600, supersample = 2;
  std::vector<std::string> sets;
  bool no_ground = false, no_overlays = false;
  // --video: the run as an MP4
  std::string video, from, to;
  double fps = 30.0, speed = 1.0;
  bool timestamp = true, quiet = false;
};

template <class T>
T parse_arg(const std::string& text, const char* option) {
  dsl::Node n;
  n.kind = dsl::Node::Kind::Scalar;
  n.scalar = text;
  n.loc = {option, 0, 0};
  dsl::ParseContext ctx;
  T v{};
  dsl::read_value(n, v, option, ctx, {});
  if (!ctx.diags.empty()) throw InputError(std::move(ctx.diags));
  return v;
}

dsl::RenderConfig config(const RenderArgs& a) {
  dsl::RenderConfig c;
  c.width = a.width;
  c.height = a.height;
  c.supersample = a.supersample;
  c.views = {a.view};
  c.ground.show = !a.no_ground;
  if (a.no_overlays) c.overlays = {false, false, false, false, c.overlays.contact_height};
  c.video = dsl::VideoMode::Off;
  if (a.width < 16 || a.height < 16 || a.width > 8192 || a.height > 8192)
    throw InputError(SourceLoc{"--width/--height", 0, 0}, "", "image size must be 16 to 8192 pixels a side", "");
  if (a.supersample < 1 || a.supersample > 4) throw InputError(SourceLoc{"--supersample", 0, 0}, "", "supersample must be 1 to 4", "");
  render::validate_render(c, 0, 0, {}, "--view", "--view");
  return c;
}

struct LoadedRobot {
  model::Model model;
  mesh::RobotMeshes meshes;
};

LoadedRobot load_robot_file(const std::string& file, const std::vector<dsl::Override>& overrides) {
  dsl::SourceMap sources;
  const auto cfg = dsl::load_robot(file, overrides, &sources);
  auto m = model::compile_model(cfg, "", &sources);
  auto meshes = mesh::load_robot_meshes(cfg, m, &sources, "robot.");
  return {std::move(m), std::move(meshes)};
}

void render_pose(const RenderArgs& a, const std::vector<dsl::Override>& overrides) {
  if (a.out.empty()) throw InputError(SourceLoc{"-o", 0, 0}, "-o", "no output file", "give -o pose.png");
  auto cfg = config(a);
  cfg.overlays.time_label = false;
  const auto robots = a.robots.empty() ? std::vector<std::string>{shipped_robot_file()} : a.robots;
  std::vector<render::Image> panels;
  render::Renderer r;
  for (const auto& file : robots) {
    const auto robot = load_robot_file(file, overrides);
    const auto pose = a.pose.empty() ? render::zero_pose(robot.model) : render::load_pose(robot.model, a.pose);
    render::Timeline tl;
    tl.pose = [pose](double) { return pose; };
    auto img = render::render_frame(r, robot.model, robot.meshes, tl, 0.0, a.view, cfg);
    if (robots.size() > 1) render::draw_text(img, robot.model.name, 0.02 * img.width, 0.02 * img.width + 0.045 * img.height, std::max(10.0, 0.045 * img.height));
    panels.push_back(std::move(img));
  }
  const auto out = panels.size() == 1 ? panels.front() : render::side_by_side(panels);
  render::write_png(out, a.out);
  fmt::print("{}\n", a.out);
}

// The robot a run used: --robot, else its scenario file with the run's overrides (manifest.json).
LoadedRobot load_run_robot(const RenderArgs& a, const std::vector<dsl::Override>& overrides, const std::filesystem::path& run) {
  if (a.robots.size() > 1) throw InputError(SourceLoc{"--robot", 0, 0}, "--robot", "a run is drawn with one robot", "");
  if (!a.robots.empty()) return load_robot_file(a.robots.front(), overrides);
  auto rr = render::load_run_robot(run, "give the robot with --robot");
  return LoadedRobot{std::move(rr.model), std::move(rr.meshes)};
}

void render_run(const RenderArgs& a, const std::vector<dsl::Override>& overrides) {
  if (a.at.empty()) throw InputError(SourceLoc{"--at", 0, 0}, "--at", "no time given", "e.g. --at 1.2s, or --video run.mp4");
  const double t = parse_arg<dsl::Time>(a.at, "--at").si;
  const std::filesystem::path run = a.run;
  const auto signals = record::SignalTable::read(run);
  const LoadedRobot robot = load_run_robot(a, overrides, run);
  const auto tl = render::recorded_timeline(robot.model, signals);
  if (t < tl.start - 1e-9 || t > tl.end + 1e-9)
    throw InputError(SourceLoc{"--at", 0, 0}, "--at", fmt::format("time {:g} s is outside the run ({:g} s to {:g} s)", t, tl.start, tl.end), "");
  const auto cfg = config(a);
  render::Renderer r;
  const auto img = render::render_frame(r, robot.model, robot.meshes, tl, t, a.view, cfg);
  const std::filesystem::path out = a.out.empty() ? run / "snapshots" / fmt::format("render_{}_{:.3f}s.png", a.view, t) : std::filesystem::path(a.out);
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
  render::write_png(img, out);
  fmt::print("{}\n", out.string());
}

// Refused before anything is drawn: every problem with the options, the output file and the
// run folder is exit 2 naming the option or file; a missing ffmpeg is exit 1 (nothing wrong
// with the input, the command cannot run here).
void render_video(const RenderArgs& a, const std::vector<dsl::Override>& overrides) {
  auto bad = [](const char* option, const std::string& message, const std::string& hint = {}) {
    return InputError(SourceLoc{option, 0, 0}, option, message, hint);
  };
  if (!a.at.empty()) throw bad("--at", "--at draws one frame; a video shows a span", "use --from and --to with --video");
  if (!a.out.empty()) throw bad("-o", "the video is written to the --video file", "leave out -o");
  const std::filesystem::path file = a.video;
  if (file.extension() != ".mp4") throw bad("--video", "'" + a.video + "' is not a .mp4 file", "the video is MP4 (H.264), e.g. --video run.mp4");
  if (std::filesystem::is_directory(file)) throw bad("--video", "'" + a.video + "' is a folder", "give a file, e.g. --video run.mp4");
  if (!(a.fps >= 1 && a.fps <= 240)) throw bad("--fps", fmt::format("{:g} frames per second: must be 1 to 240", a.fps));
  if (!(a.speed >= 0.001 && a.speed <= 1000)) throw bad("--speed", fmt::format("speed {:g}: must be 0.001 to 1000 simulated seconds per video second", a.speed), "0.5 is half speed, 2 twice as fast");
  const auto cfg = config(a);  // the view and the frame size
  // The times' syntax before anything is read; their range once the run's span is known.
  const std::optional<double> from = a.from.empty() ? std::nullopt : std::optional(parse_arg<dsl::Time>(a.from, "--from").si);
  const std::optional<double> to = a.to.empty() ? std::nullopt : std::optional(parse_arg<dsl::Time>(a.to, "--to").si);
  const std::filesystem::path run = a.run;
  if (!std::filesystem::is_directory(run)) throw InputError(SourceLoc{a.run, 0, 0}, "", "no such run folder", "give the folder `blaberus run` made");
  // A run still being written (or killed while it was) has no complete signals to draw.
  if (std::ifstream in(run / "manifest.json"); in) {
    const auto j = nlohmann::json::parse(in, nullptr, false);
    const std::string status = j.is_object() ? j.value("status", "") : "";
    if (status == "running")
      throw InputError(SourceLoc{(run / "manifest.json").string(), 0, 0}, "status", "the run has not finished (status 'running')",
                       "wait for it to end, or render a finished run");
  }
  const auto signals = record::SignalTable::read(run);
  if (signals.rows() < 2) throw InputError(SourceLoc{signals.source().string(), 0, 0}, "", fmt::format("{} logged rows: a video needs at least two", signals.rows()), "");
  const LoadedRobot robot = load_run_robot(a, overrides, run);
  const auto tl = render::recorded_timeline(robot.model, signals);
  render::VideoOptions o;
  o.from = from.value_or(tl.start);
  o.to = to.value_or(tl.end);
  o.fps = a.fps;
  o.speed = a.speed;
  o.view = a.view;
  o.timestamp = a.timestamp;
  const std::string span = fmt::format("the run goes from {:g} s to {:g} s", tl.start, tl.end);
  if (o.from < tl.start - 1e-9 || o.from > tl.end + 1e-9) throw bad("--from", fmt::format("time {:g} s is outside the run", o.from), span);
  if (o.to < tl.start - 1e-9 || o.to > tl.end + 1e-9) throw bad("--to", fmt::format("time {:g} s is outside the run", o.to), span);
  if (o.to <= o.from) throw bad("--to", fmt::format("--to {:g} s is not after --from {:g} s", o.to, o.from), span);
  const double frames = std::floor((o.to - o.from) * o.fps / o.speed + 1e-9) + 1;
  if (frames > static_cast<double>(render::kMaxVideoFrames))
    throw bad("--speed", fmt::format("{:g} s at {:g} fps and speed {:g} would be {:.0f} frames (at most {})", o.to - o.from, o.fps, o.speed, frames,
                                     render::kMaxVideoFrames), "a higher --speed, a lower --fps or a shorter --from/--to");
  if (render::find_ffmpeg().empty())
    throw RunError("ffmpeg is not on PATH, so no video can be made (Debian: apt-get install ffmpeg; engine/tools/install-packages.sh installs it)");
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  Progress progress(a.quiet ? Progress::Mode::Off : Progress::Mode::Auto);
  const auto res = render::write_video(robot.model, robot.meshes, tl, cfg, o, file,
                                       [&](std::size_t done, std::size_t total) { progress.update("video", done, total, "frames"); });
  progress.finish();
  fmt::print("{}: {} frames, {:.2f} s at {:g} fps, {:g} s to {:g} s of the run at speed {:g}, {} x {}, view {}\n", file.string(), res.frames,
             res.seconds, o.fps, o.from, o.to, o.speed, cfg.width, cfg.height, o.view);
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  auto* c = app.add_subcommand("render", "Render a pose, or a moment of a finished run, to PNG, or a finished run to MP4 (headless OpenGL).\n"
                                         "Examples: blaberus render --robot scenarios/robots/robot5.yaml --pose scenarios/poses/standing.yaml --view iso -o pose.png\n"
                                         "          blaberus render output/RUN --at 1.2s --view side\n"
                                         "          blaberus render output/RUN --video run.mp4 --view follow --fps 30 --speed 0.5\n"
                                         "          blaberus render --robot A.yaml --robot B.yaml --pose P.yaml --view top -o compare.png");
  c->add_option("run", a->run, "a finished run folder (re-render it at --at, or as a video with --video)");
  c->add_option("--robot", a->robots, "robot file; give two or more to draw them side by side (default: the shipped Robot V)")
      ->check(CLI::ExistingFile);
  c->add_option("--pose", a->pose, "pose file (default: every joint at 0)");
  c->add_option("--at", a->at, "time in the run, e.g. 1.2s");
  c->add_option("--view", a->view, "iso | side | top | front | follow (iso's direction, centred on the body)")->capture_default_str();
  c->add_option("-o,--out", a->out, "PNG file to write");
  c->add_option("--width", a->width, "image width in pixels")->capture_default_str();
  c->add_option("--height", a->height, "image height in pixels")->capture_default_str();
  c->add_option("--supersample", a->supersample, "anti-aliasing factor 1..4")->capture_default_str();
  c->add_option("--set", a->sets, "override a robot key, e.g. robot.legs.front.coxa_inclination=0deg");
  c->add_flag("--no-ground", a->no_ground, "leave out the ground plane");
  c->add_flag("--no-overlays", a->no_overlays, "no traces, contact markers, support polygon or time label");
  c->add_option("--video", a->video, "with a run folder: write the run as an MP4 (H.264) to this file (needs ffmpeg)");
  // Options that only mean something for a video: given without --video they are refused.
  const std::vector<CLI::Option*> video_only{
      c->add_option("--fps", a->fps, "video frames per second")->capture_default_str(),
      c->add_option("--speed", a->speed, "video playback: simulated seconds per video second (0.5: half speed)")->capture_default_str(),
      c->add_option("--from", a->from, "video: first time shown, e.g. 2s (default: the run's start)"),
      c->add_option("--to", a->to, "video: last time shown (default: the run's end)"),
      c->add_flag("--timestamp,!--no-timestamp", a->timestamp, "video: the time in each frame's corner (default on)"),
      c->add_flag("--quiet", a->quiet, "video: no progress on stderr")};
  c->callback([a, video_only] {
    for (const auto* o : video_only)
      if (a->video.empty() && o->count() > 0)
        throw InputError(SourceLoc{o->get_name(), 0, 0}, o->get_name(), o->get_name() + " is an option of --video", "blaberus render RUN --video run.mp4 " + o->get_name() + " ...");
    std::vector<dsl::Override> overrides;
    for (const auto& s : a->sets) overrides.push_back(dsl::parse_override(s));
    if (a->run.empty()) {
      if (!a->at.empty()) throw InputError(SourceLoc{"--at", 0, 0}, "--at", "--at needs a run folder", "blaberus render RUN --at 1.2s");
      if (!a->video.empty()) throw InputError(SourceLoc{"--video", 0, 0}, "--video", "--video needs a run folder", "blaberus render RUN --video run.mp4");
      render_pose(*a, overrides);
    } else {
      if (!a->pose.empty()) throw InputError(SourceLoc{"--pose", 0, 0}, "--pose", "a run is drawn from its signals, not a pose file", "");
      if (a->video.empty()) render_run(*a, overrides);
      else render_video(*a, overrides);
    }
  });
}

}  // namespace blaberus::cli
