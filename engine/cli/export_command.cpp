// blaberus export urdf: the robot model as URDF for ROS tools.
#include <fmt/format.h>

#include "cli/cli_values.h"
#include "cli/commands.h"
#include "common/atomic_file.h"
#include "dsl/scenario.h"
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
}

}  // namespace blaberus::cli
