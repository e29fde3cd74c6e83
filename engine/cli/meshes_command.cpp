// blaberus meshes generate: write the parametric segment meshes of a robot file.
#include <fmt/format.h>

#include "cli/cli_values.h"
#include "cli/commands.h"
#include "common/errors.h"
#include "dsl/scenario.h"
#include "mesh/generate.h"

namespace blaberus::cli {
namespace {

struct MeshesArgs {
  std::string robot = shipped_robot_file();
  std::string out = "meshes/robot5";
  std::string format = "stl";
  std::string unit;  // default: 1 m for glTF (the format's unit), 1 mm for the others (CAD's)
  std::vector<std::string> sets;
};

void run_generate(const MeshesArgs& a) {
  const auto format = mesh::parse_mesh_format(a.format);
  const bool gltf = format == mesh::MeshFormat::Gltf;
  const std::string unit_text = a.unit.empty() ? (gltf ? "1 m" : "1 mm") : a.unit;
  dsl::Length unit;
  std::vector<Diagnostic> diags;
  if (!read_cli_quantity(unit_text, {"--unit", 0, 0}, "--unit", unit, diags)) throw InputError(std::move(diags));
  if (!(unit.si > 0)) throw InputError(SourceLoc{"--unit", 0, 0}, "--unit", "the file unit must be a positive length", "e.g. --unit \"1 mm\"");
  if (gltf && unit.si != 1.0)
    throw InputError(SourceLoc{"--unit", 0, 0}, "--unit", "glTF 2.0 is in metres, not " + unit_text + ": viewers would draw the robot at the wrong size",
                     "leave --unit out for glTF");
  const auto robot = load_robot_args(a.robot, a.sets);
  const auto& m = robot.model;
  const auto files = mesh::write_generated_meshes(m, a.out, format, unit.si);
  fmt::print("{} meshes of {} (model {}) in {}, one file unit = {}:\n", files.size(), m.name, m.fingerprint, a.out, unit_text);
  for (const auto& f : files) fmt::print("  {:<18} {}\n", f.key, f.file.string());
  fmt::print("A robot file names them under meshes: (see meshes/README.md), e.g.\n"
             "  meshes: {{legs: {{front: {{femur: {{file: ../../meshes/robot5/front_femur.stl, unit: {}}}}}}}}}\n", unit_text);
}

}  // namespace

void add_meshes_command(CLI::App& app) {
  auto a = std::make_shared<MeshesArgs>();
  auto* c = app.add_subcommand("meshes", "Segment meshes.");
  c->require_subcommand(1);
  auto* g = c->add_subcommand("generate", "Write the parametric meshes (body frame and every leg segment) built from a robot file's geometry.\n"
                                          "Example: blaberus meshes generate --robot scenarios/robots/robot5.yaml -o meshes/robot5");
  g->add_option("--robot", a->robot, "robot file")->capture_default_str()->check(CLI::ExistingFile);
  g->add_option("-o,--out", a->out, "folder to write into")->capture_default_str();
  g->add_option("--format", a->format, "stl | gltf | obj | ply")->capture_default_str();
  g->add_option("--unit", a->unit, "length of one file unit, e.g. '1 mm' (default: 1 mm; glTF is always in metres)");
  g->add_option("--set", a->sets, "override a robot key");
  g->callback([a] { run_generate(*a); });
}

}  // namespace blaberus::cli
