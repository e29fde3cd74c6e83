#include "render/camera.h"

#include <algorithm>
#include <cmath>

namespace blaberus::render {

Eigen::Matrix4d Camera::view() const {
  const Eigen::Vector3d f = (target - eye).normalized();
  Eigen::Vector3d u = up.normalized();
  if (std::abs(f.dot(u)) > 0.999) u = f.unitOrthogonal();
  const Eigen::Vector3d s = f.cross(u).normalized();
  const Eigen::Vector3d t = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = t.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -t.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4d Camera::projection(double aspect) const {
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  if (orthographic) {
    const double h = half_height, w = half_height * aspect;
    p(0, 0) = 1.0 / w;
    p(1, 1) = 1.0 / h;
    p(2, 2) = -2.0 / (far - near);
    p(2, 3) = -(far + near) / (far - near);
    p(3, 3) = 1.0;
  } else {
    const double f = 1.0 / std::tan(0.5 * fov_y);
    p(0, 0) = f / aspect;
    p(1, 1) = f;
    p(2, 2) = (far + near) / (near - far);
    p(2, 3) = 2.0 * far * near / (near - far);
    p(3, 2) = -1.0;
  }
  return p;
}

Eigen::Vector2d Camera::project(const Eigen::Vector3d& p, int w, int h) const {
  const Eigen::Vector4d c = projection(static_cast<double>(w) / h) * view() * p.homogeneous();
  const Eigen::Vector2d ndc = c.head<2>() / c.w();
  return {(ndc.x() + 1.0) * 0.5 * w, (1.0 - ndc.y()) * 0.5 * h};
}

bool parse_view_preset(const std::string& name, ViewPreset& out) {
  if (name == "iso") out = ViewPreset::Iso;
  else if (name == "side") out = ViewPreset::Side;
  else if (name == "top") out = ViewPreset::Top;
  else if (name == "front") out = ViewPreset::Front;
  else if (name == "follow") out = ViewPreset::Follow;
  else return false;
  return true;
}

namespace {

// Frames the box: centre as target, the distance and size fitted to the box's corners.
void fit(Camera& c, const Eigen::AlignedBox3d& box, double aspect, double margin) {
  const double radius = std::max(0.5 * box.diagonal().norm(), 1e-3);
  const Eigen::Vector3d dir = (c.eye - c.target).normalized();
  c.target = box.center();
  c.eye = c.target + dir * 4.0 * radius;
  c.near = 0.5 * radius;
  c.far = 8.0 * radius;
  const Eigen::Matrix4d v = c.view();
  double hx = 0, hy = 0;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector4d q = v * box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)).homogeneous();
    hx = std::max(hx, std::abs(q.x()));
    hy = std::max(hy, std::abs(q.y()));
  }
  c.half_height = margin * std::max({hy, hx / aspect, 1e-3});
}

// Side-on views (front, side) of a robot wider than tall leave the height slack; centring
// the box left a band of empty ground under the feet as tall as the sky above. Put the box's
// bottom near the lower edge instead, so the robot stands low in the picture on a thin strip
// of ground.
void stand_low(Camera& c, const Eigen::AlignedBox3d& box) {
  const Eigen::Matrix4d v = c.view();
  double ymin = 0;
  for (int i = 0; i < 8; ++i)
    ymin = std::min(ymin, (v * box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)).homogeneous()).y());
  const double want = -0.86 * c.half_height;
  if (ymin <= want) return;
  const Eigen::Vector3d up = c.up.normalized();
  c.target += up * (ymin - want);
  c.eye += up * (ymin - want);
}

}  // namespace

Camera preset_camera(ViewPreset v, const Eigen::AlignedBox3d& box, double aspect, double margin) {
  Camera c;
  c.orthographic = true;
  c.target = Eigen::Vector3d::Zero();
  switch (v) {
    case ViewPreset::Iso:
    case ViewPreset::Follow: c.eye = Eigen::Vector3d(1.0, -1.0, 0.8); break;
    case ViewPreset::Side: c.eye = Eigen::Vector3d(0, -1, 0); break;
    case ViewPreset::Top:
      c.eye = Eigen::Vector3d(0, 0, 1);
      c.up = Eigen::Vector3d::UnitY();
      break;
    case ViewPreset::Front: c.eye = Eigen::Vector3d(1, 0, 0); break;
  }
  fit(c, box, aspect, margin);
  if (v == ViewPreset::Front || v == ViewPreset::Side) stand_low(c, box);
  return c;
}

Camera free_camera(const dsl::CameraConfig& cc, const Eigen::AlignedBox3d& box, double aspect) {
  Camera c;
  c.eye = Eigen::Vector3d(cc.eye[0].si, cc.eye[1].si, cc.eye[2].si);
  c.target = Eigen::Vector3d(cc.target[0].si, cc.target[1].si, cc.target[2].si);
  c.up = Eigen::Vector3d(cc.up[0], cc.up[1], cc.up[2]);
  if (c.up.squaredNorm() == 0) c.up = Eigen::Vector3d::UnitZ();
  c.orthographic = cc.projection == dsl::Projection::Orthographic;
  c.fov_y = cc.fov.si;
  const double dist = (c.target - c.eye).norm();
  const double radius = 0.5 * box.diagonal().norm();
  c.near = std::max(1e-3, 0.05 * dist);
  c.far = dist + 4.0 * std::max(radius, 1.0);
  if (c.orthographic) {
    if (cc.view_height) {
      c.half_height = 0.5 * cc.view_height->si;
    } else {
      const Eigen::Matrix4d v = c.view();
      double hx = 0, hy = 0;
      for (int i = 0; i < 8; ++i) {
        const Eigen::Vector4d q = v * box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)).homogeneous();
        hx = std::max(hx, std::abs(q.x()));
        hy = std::max(hy, std::abs(q.y()));
      }
      c.half_height = 1.12 * std::max({hy, hx / aspect, 1e-3});
    }
    c.near = -c.far;  // orthographic: keep everything in front of and behind the eye plane
  }
  return c;
}

}  // namespace blaberus::render
