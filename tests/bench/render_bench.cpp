// One 1280 x 720 snapshot of Robot V standing, with 2 x 2 supersampling, ground grid and
// overlays, on Mesa's CPU renderer: the scene build, the OpenGL draw and the downsampling, and
// separately the PNG encoding. Target: under 0.5 s per snapshot.
#include <benchmark/benchmark.h>

#include "dsl/scenario.h"
#include "mesh/robot_meshes.h"
#include "render/gl_renderer.h"
#include "render/snapshots.h"

namespace {

using namespace blaberus;

struct Robot {
  model::Model model;
  mesh::RobotMeshes meshes;
  render::RobotPose pose;
};

const Robot& robot5() {
  static const Robot r = [] {
    dsl::SourceMap s;
    const auto cfg = dsl::load_robot(std::string(BLABERUS_SOURCE_DIR) + "/scenarios/robots/robot5.yaml", {}, &s);
    auto m = model::compile_model(cfg, "", &s);
    auto meshes = mesh::load_robot_meshes(cfg, m, &s);
    auto pose = render::load_pose(m, std::string(BLABERUS_SOURCE_DIR) + "/scenarios/poses/standing.yaml");
    return Robot{std::move(m), std::move(meshes), std::move(pose)};
  }();
  return r;
}

void BM_Snapshot1280x720(benchmark::State& state) {
  const auto& r = robot5();
  dsl::RenderConfig cfg;
  cfg.width = 1280;
  cfg.height = 720;
  cfg.supersample = static_cast<int>(state.range(0));
  render::Timeline tl;
  tl.pose = [&r](double) { return r.pose; };
  render::Renderer renderer;
  for (auto _ : state) {
    auto img = render::render_frame(renderer, r.model, r.meshes, tl, 0.0, "iso", cfg);
    benchmark::DoNotOptimize(img.rgba.data());
  }
}
BENCHMARK(BM_Snapshot1280x720)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);

void BM_PngEncode1280x720(benchmark::State& state) {
  const auto& r = robot5();
  dsl::RenderConfig cfg;
  cfg.width = 1280;
  cfg.height = 720;
  render::Timeline tl;
  tl.pose = [&r](double) { return r.pose; };
  render::Renderer renderer;
  const auto img = render::render_frame(renderer, r.model, r.meshes, tl, 0.0, "iso", cfg);
  const auto file = std::filesystem::temp_directory_path() / "blaberus_bench_snapshot.png";
  for (auto _ : state) render::write_png(img, file);
  std::filesystem::remove(file);
}
BENCHMARK(BM_PngEncode1280x720)->Unit(benchmark::kMillisecond);

}  // namespace
