// blaberus render: snapshots without running anything. A pose of one or more robot files
// (several side by side), or any moment of a finished run from its recorded signals.
#include <fmt/format.h>

#include <iostream>

#include "cli/cli_values.h"
#include "cli/commands.h"
#include "common/errors.h"
#include "dsl/scenario.h"
#include "mesh/robot_meshes.h"
#include "render/image.h"
#include "render/run_robot.h"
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

void render_run(const RenderArgs& a, const std::vector<dsl::Override>& overrides) {
  if (a.at.empty()) throw InputError(SourceLoc{"--at", 0, 0}, "--at", "no time given", "e.g. --at 1.2s");
  const double t = parse_arg<dsl::Time>(a.at, "--at").si;
  const std::filesystem::path run = a.run;
  const auto signals = record::SignalTable::read(run);
  std::string robot_file;
  LoadedRobot robot = [&] {
    if (a.robots.size() > 1) throw InputError(SourceLoc{"--robot", 0, 0}, "--robot", "a run is drawn with one robot", "");
    if (!a.robots.empty()) return load_robot_file(a.robots.front(), overrides);
    // The robot the run used: its scenario file with the run's overrides.
    auto rr = render::load_run_robot(run, "give the robot with --robot");
    return LoadedRobot{std::move(rr.model), std::move(rr.meshes)};
  }();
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

}  // namespace

void add_render_command(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  auto* c = app.add_subcommand("render", "Render a pose, or a moment of a finished run, to PNG (headless OpenGL).\n"
                                         "Examples: blaberus render --robot scenarios/robots/robot5.yaml --pose scenarios/poses/standing.yaml --view iso -o pose.png\n"
                                         "          blaberus render output/RUN --at 1.2s --view side\n"
                                         "          blaberus render --robot A.yaml --robot B.yaml --pose P.yaml --view top -o compare.png");
  c->add_option("run", a->run, "a finished run folder (re-render it at --at)");
  c->add_option("--robot", a->robots, "robot file; give two or more to draw them side by side (default: the shipped Robot V)")
      ->check(CLI::ExistingFile);
  c->add_option("--pose", a->pose, "pose file (default: every joint at 0)");
  c->add_option("--at", a->at, "time in the run, e.g. 1.2s");
  c->add_option("--view", a->view, "iso | side | top | front")->capture_default_str();
  c->add_option("-o,--out", a->out, "PNG file to write");
  c->add_option("--width", a->width, "image width in pixels")->capture_default_str();
  c->add_option("--height", a->height, "image height in pixels")->capture_default_str();
  c->add_option("--supersample", a->supersample, "anti-aliasing factor 1..4")->capture_default_str();
  c->add_option("--set", a->sets, "override a robot key, e.g. robot.legs.front.coxa_inclination=0deg");
  c->add_flag("--no-ground", a->no_ground, "leave out the ground plane");
  c->add_flag("--no-overlays", a->no_overlays, "no traces, contact markers, support polygon or time label");
  c->callback([a] {
    std::vector<dsl::Override> overrides;
    for (const auto& s : a->sets) overrides.push_back(dsl::parse_override(s));
    if (a->run.empty()) {
      if (!a->at.empty()) throw InputError(SourceLoc{"--at", 0, 0}, "--at", "--at needs a run folder", "blaberus render RUN --at 1.2s");
      render_pose(*a, overrides);
    } else {
      if (!a->pose.empty()) throw InputError(SourceLoc{"--pose", 0, 0}, "--pose", "a run is drawn from its signals, not a pose file", "");
      render_run(*a, overrides);
    }
  });
}

}  // namespace blaberus::cli
