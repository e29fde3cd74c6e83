#pragma once
// The robot a finished run used, found from its run folder alone: manifest.json names the
// scenario file and the run's --set overrides and ROM set; the scenario, loaded again with them,
// gives the model and the meshes. `blaberus render RUN --at T` and `blaberus export gltf RUN`
// both start here, so they draw the same robot.
#include <filesystem>
#include <string>

#include "dsl/scenario.h"
#include "mesh/robot_meshes.h"
#include "model/model.h"

namespace blaberus::render {

struct RunRobot {
  dsl::LoadedScenario loaded;  // the scenario as the run resolved it (terrain, backend, ...)
  model::Model model;
  mesh::RobotMeshes meshes;
  std::string status;  // the manifest's status: running | complete | failed | interrupted
};

// InputError naming manifest.json when it is missing, not JSON, or names a scenario file that is
// not here (the hint: run from the folder the run was made in, and `other_robot_hint`, what a
// command offers instead, e.g. render's "give the robot with --robot").
RunRobot load_run_robot(const std::filesystem::path& run, const std::string& other_robot_hint = "");

}  // namespace blaberus::render
