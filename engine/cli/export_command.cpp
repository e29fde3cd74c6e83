// blaberus export urdf: the robot model as URDF for ROS tools.
// blaberus export gltf: a finished run as an animated binary glTF (gltf/run_export.h).
// blaberus export html: a run folder's report.html written again (html/run_report_html.h).
#include <fmt/format.h>

#include <chrono>
#include <filesystem>

#include "cli/cli_values.h"
#include "cli/commands.h"
#include "common/atomic_file.h"
#include "common/errors.h"
#include "dsl/quantity_types.h"
#include "dsl/scenario.h"
#include "gltf/run_export.h"
#include "html/run_report_html.h"
#include "mesh/robot_meshes.h"
#include "urdf/urdf_export.h"

namespace blaberus::cli {
namespace {

struct ExportArgs {
  std::string robot = shipped_robot_file();
  std::string out;
  std::string rom;
  std::string mesh_prefix;
  std::vector<std::string> sets;
};

void run_urdf(const ExportArgs& a) {
  const auto robot = load_robot_args(a.robot, a.sets, a.rom);
  const auto& m = robot.model;
  const auto meshes = mesh::load_robot_meshes(robot.cfg, m, &robot.sources, "robot.");
  urdf::UrdfOptions o;
  o.mesh_prefix = a.mesh_prefix;
  write_file_atomic(a.out, urdf::export_urdf(m, meshes, o));
  fmt::print("{}: {} with ROM set '{}' (model {})\n", a.out, m.name, m.rom_set, m.fingerprint);
}

struct GltfArgs {
  std::string run;
  std::string out;
  std::string from, to;
  bool ground = false, foot_paths = false;
};

std::optional<double> time_arg(const std::string& text, const char* option) {
  if (text.empty()) return std::nullopt;
  std::vector<Diagnostic> diags;
  dsl::Time t{};
  if (!read_cli_quantity(text, SourceLoc{option, 0, 0}, option, t, diags)) throw InputError(std::move(diags));
  return t.si;
}

void run_gltf(const GltfArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  gltf::ExportOptions o;
  o.from = time_arg(a.from, "--from");
  o.to = time_arg(a.to, "--to");
  o.ground = a.ground;
  o.foot_paths = a.foot_paths;
  const std::filesystem::path run = a.run;
  if (!std::filesystem::is_directory(run))
    throw InputError(SourceLoc{a.run, 0, 0}, "", "no run folder here", "give a folder written by blaberus run");
  const auto robot = render::load_run_robot(run);
  // A run still writing (or killed while it did) has a manifest that says so; its signals end early.
  if (robot.status != "complete" && robot.status != "failed")
    throw InputError(SourceLoc{(run / "manifest.json").string(), 0, 0}, "status",
                     "the run is not finished (status '" + robot.status + "')", "export a run whose manifest says complete (or failed)");
  const auto signals = record::SignalTable::read(run);
  gltf::ExportSummary sum;
  const std::string glb = gltf::export_run_glb(robot, signals, o, &sum);
  const std::filesystem::path out = a.out;
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
  write_file_atomic(out, glb);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  fmt::print("{}: {} s to {} s of {} ({} keyframes, {} nodes, {} channels, {} triangles{}{}), {:.1f} kB in {:.2f} s\n", out.string(),
             sum.start, sum.end, robot.model.name, sum.samples, sum.nodes, sum.channels, sum.triangles, sum.ground.empty() ? "" : "; ",
             sum.ground, glb.size() / 1e3, secs);
}

void run_html(const std::string& run) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!std::filesystem::is_directory(run))
    throw InputError(SourceLoc{run, 0, 0}, "", "no run folder here", "give a folder written by blaberus run");
  const auto sum = html::write_run_report_html(run);
  for (const auto& n : sum.notes) fmt::print(stderr, "warning: {}\n", n);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  fmt::print("{}/report.html: {}, {:.1f} kB in {:.2f} s{}\n", run, sum.replay ? "with the 3-D replay" : sum.why_no_replay, sum.bytes / 1e3, secs,
             sum.script_present ? "" : " (no replay script: run bash engine/tools/install-web.sh)");
}

}  // namespace

void add_export_command(CLI::App& app) {
  auto a = std::make_shared<ExportArgs>();
  auto* c = app.add_subcommand("export", "Export the robot model to other tools.");
  c->require_subcommand(1);
  auto* u = c->add_subcommand("urdf", "Write the robot as URDF (links, joints with ROM limits, inertias, meshes) for RViz and Gazebo.\n"
                                      "Example: blaberus export urdf --robot scenarios/robots/robot5.yaml -o robot5.urdf");
  u->add_option("--robot", a->robot, "robot file")->capture_default_str()->check(CLI::ExistingFile);
  u->add_option("-o,--out", a->out, "URDF file to write")->required();
  u->add_option("--rom", a->rom, "ROM set for the joint limits (default: the robot's default_rom)");
  u->add_option("--mesh-prefix", a->mesh_prefix, "write mesh files as PREFIX + file name (e.g. package://robot5_description/meshes/)");
  u->add_option("--set", a->sets, "override a robot key");
  u->callback([a] { run_urdf(*a); });

  auto g = std::make_shared<GltfArgs>();
  auto* gl = c->add_subcommand("gltf", "Write a finished run as an animated binary glTF 2.0 file (.glb) for Blender, the three.js editor and\n"
                                       "any glTF viewer: the robot's nodes and meshes, animated from the recorded joint angles and body pose.\n"
                                       "Example: blaberus export gltf output/RUN -o run.glb --ground --foot-paths");
  gl->add_option("run", g->run, "a finished run folder")->required();
  gl->add_option("-o,--out", g->out, ".glb file to write")->required();
  gl->add_option("--from", g->from, "start of the exported window, e.g. 1s (default: the run's start)");
  gl->add_option("--to", g->to, "end of the exported window, e.g. 4.5s (default: the run's end)");
  gl->add_flag("--ground", g->ground, "add the ground: a plane, or the run's terrain (step, waves, heightfield)");
  gl->add_flag("--foot-paths", g->foot_paths, "add each foot's recorded path as a line strip");
  gl->callback([g] { run_gltf(*g); });

  auto h = std::make_shared<std::string>();
  auto* ht = c->add_subcommand("html", "Write a run folder's report.html again: report.md's content and a 3-D replay of the run with plots\n"
                                       "(opens from disk, no network). Runs write it themselves; this is for older runs or after install-web.sh.\n"
                                       "Example: blaberus export html output/RUN");
  ht->add_option("run", *h, "a run folder")->required();
  ht->callback([h] { run_html(*h); });
}

}  // namespace blaberus::cli
