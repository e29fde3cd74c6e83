#pragma once
// Offscreen OpenGL through OSMesa (Mesa's software rasteriser, llvmpipe): no display, no GPU.
// Lit, shaded meshes (fixed-function GL, two directional lights), the ground plane with its
// grid, overlays, supersampling, and the time label written with cairo afterwards.
#include <memory>

#include "dsl/render_config.h"
#include "render/camera.h"
#include "render/image.h"
#include "render/scene.h"

namespace blaberus::render {

// Colours of everything that is not the robot (unlit, so they appear exactly in the image).
struct Palette {
  Rgb background{233, 238, 245};
  Rgb ground{214, 209, 199};
  Rgb grid_minor{190, 185, 175};
  Rgb grid_major{150, 145, 136};
  Rgb contact{220, 30, 40};
  Rgb support{40, 160, 90};
};

struct FrameOptions {
  int width = 800, height = 600;
  int supersample = 2;
  dsl::GroundConfig ground;
  Palette palette;
};

class Renderer {
 public:
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws the scene. InputError when the size exceeds what OSMesa can draw; RunError when no
  // OpenGL context can be made.
  Image render(const Scene& scene, const Camera& camera, const FrameOptions& opt);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace blaberus::render
