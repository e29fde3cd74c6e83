#pragma once
// Robot V with its meshes and the shipped standing pose, loaded once per test binary: what the
// render and video tests draw.
#include "dsl/scenario.h"
#include "mesh/robot_meshes.h"
#include "model/model.h"
#include "render/robot_pose.h"
#include "test_support.h"

namespace blaberus::test {

struct RenderRobot {
  model::Model model;
  mesh::RobotMeshes meshes;
  render::RobotPose standing;
};

inline const RenderRobot& render_robot() {
  static const RenderRobot f = [] {
    dsl::SourceMap sources;
    const auto cfg = dsl::load_robot(robot5_file(), {}, &sources);
    auto m = model::compile_model(cfg, "", &sources);
    auto meshes = mesh::load_robot_meshes(cfg, m, &sources);
    auto pose = render::load_pose(m, source_dir() / "scenarios/poses/standing.yaml");
    return RenderRobot{std::move(m), std::move(meshes), std::move(pose)};
  }();
  return f;
}

}  // namespace blaberus::test
