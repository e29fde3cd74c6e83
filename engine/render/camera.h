#pragma once
// Cameras: the presets (iso, side, top, front, follow) framed on what is drawn, and free cameras from a
// scenario. The same matrices drive OpenGL and the tests' projection of kinematics points.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "dsl/render_config.h"

namespace blaberus::render {

struct Camera {
  Eigen::Vector3d eye{0, 0, 1}, target{0, 0, 0}, up{0, 0, 1};
  bool orthographic = true;
  double fov_y = 0.61;        // [rad], perspective
  double half_height = 0.5;   // [m], orthographic
  double near = 0.01, far = 100.0;

  Eigen::Matrix4d view() const;
  Eigen::Matrix4d projection(double aspect) const;
  // A world point to pixel coordinates (x right, y down, pixel centres at .5) in a w x h image.
  Eigen::Vector2d project(const Eigen::Vector3d& p, int w, int h) const;
};

enum class ViewPreset { Iso, Side, Top, Front, Follow };
bool parse_view_preset(const std::string& name, ViewPreset& out);

// An orthographic preset looking at the box from its direction, with a margin around it:
//   iso    from front-right-above (x+, y-, z+), side from the right (-y), top from above (x to the
//   right, y up), front from ahead (+x). follow looks from iso's direction; its caller frames
//   the robot alone (not its traces), so over a video the camera moves with the body.
Camera preset_camera(ViewPreset v, const Eigen::AlignedBox3d& frame_box, double aspect, double margin = 1.12);

// A scenario's free camera; an orthographic one without view_height fits the box.
Camera free_camera(const dsl::CameraConfig& c, const Eigen::AlignedBox3d& frame_box, double aspect);

}  // namespace blaberus::render
