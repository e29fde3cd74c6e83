#include "render/scene.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "kinematics/segment_frames.h"

namespace blaberus::render {

PlacedRobot place_robot(const model::Model& m, const mesh::RobotMeshes& meshes, const RobotPose& pose, double contact_height) {
  PlacedRobot r;
  r.body = pose.body;
  std::vector<Eigen::Affine3d> body_from;  // per item, in the body frame
  std::vector<int> foot_item(m.legs.size(), -1);
  auto add = [&](const mesh::SegmentMesh& s, const Eigen::Affine3d& body_from_segment) {
    r.items.push_back({s.mesh, Eigen::Affine3d::Identity(), s.colour});
    body_from.push_back(body_from_segment * s.offset);
  };
  add(meshes.body, Eigen::Affine3d::Identity());
  std::vector<Eigen::Vector3d> feet_body;
  for (std::size_t l = 0; l < m.legs.size(); ++l) {
    const auto& leg = m.legs[l];
    for (const auto& f : kinematics::segment_frames(leg, pose.q[l])) {
      if (f.segment == kinematics::Segment::Foot) feet_body.push_back(f.body_from_segment.translation());
      const auto* s = meshes.find(leg.type, f.segment);
      if (!s) continue;
      if (f.segment == kinematics::Segment::Foot) foot_item[l] = static_cast<int>(r.items.size());
      add(*s, f.body_from_segment);
    }
  }
  // Lowest point and per-item lowest z with the body's rotation but no height yet.
  Eigen::Isometry3d world_body = pose.body;
  std::vector<double> item_min_z(r.items.size(), 0.0);
  double lowest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < r.items.size(); ++i) {
    const Eigen::Affine3d t = world_body * body_from[i];
    double zmin = std::numeric_limits<double>::infinity();
    for (const auto& v : r.items[i].mesh->vertices) zmin = std::min(zmin, (t * v.cast<double>()).z());
    item_min_z[i] = zmin;
    lowest = std::min(lowest, zmin);
  }
  if (pose.rest_on_ground && std::isfinite(lowest)) {
    world_body.translation().z() -= lowest;
    for (auto& z : item_min_z) z -= lowest;
  }
  r.body = world_body;
  for (std::size_t i = 0; i < r.items.size(); ++i) {
    r.items[i].world = world_body * body_from[i];
    for (const auto& v : r.items[i].mesh->vertices) r.bounds.extend(r.items[i].world * v.cast<double>());
  }
  for (std::size_t l = 0; l < m.legs.size(); ++l) {
    r.feet.push_back(world_body * feet_body[l]);
    bool c = false;
    if (l < pose.contact.size() && pose.contact[l] >= 0) c = pose.contact[l] == 1;
    else c = foot_item[l] >= 0 ? item_min_z[static_cast<std::size_t>(foot_item[l])] <= contact_height : r.feet.back().z() <= contact_height;
    r.in_contact.push_back(c);
  }
  return r;
}

Eigen::AlignedBox3d Scene::frame_box() const {
  Eigen::AlignedBox3d b = robot.bounds;
  for (const auto& t : overlays.traces)
    for (const auto& p : t) b.extend(p);
  return b;
}

std::vector<Eigen::Vector3d> support_polygon(const std::vector<Eigen::Vector3d>& points) {
  std::vector<Eigen::Vector2d> p;
  for (const auto& q : points) p.emplace_back(q.x(), q.y());
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) {
    std::vector<Eigen::Vector3d> out;
    for (const auto& q : p) out.emplace_back(q.x(), q.y(), 0.0);
    return out;
  }
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i + 1 < k; ++i) out.emplace_back(h[i].x(), h[i].y(), 0.0);
  return out;
}

std::array<float, 3> leg_colour(std::size_t leg) {
  static constexpr std::array<std::array<float, 3>, 6> c{{{0.84f, 0.15f, 0.16f}, {0.17f, 0.63f, 0.17f}, {0.12f, 0.47f, 0.71f},
                                                          {1.00f, 0.50f, 0.05f}, {0.58f, 0.40f, 0.74f}, {0.55f, 0.34f, 0.29f}}};
  return c[leg % c.size()];
}

FootTraces::FootTraces(const model::Model& m, const mesh::RobotMeshes& meshes, const Timeline& tl, double step, double contact_height)
    : m_(m), meshes_(meshes), tl_(tl), step_(step), contact_height_(contact_height) {}

std::vector<std::vector<Eigen::Vector3d>> FootTraces::until(double t, const PlacedRobot& at_t) {
  if (t <= tl_.start || step_ <= 0) return {};
  // Samples start + i * step for i < n, then t itself: n rounds up, so the samples are before
  // t and a frame's trace ends at its own feet.
  const auto n = static_cast<std::size_t>(std::max(1, static_cast<int>(std::ceil((t - tl_.start) / step_))));
  while (samples_.size() < n)
    samples_.push_back(place_robot(m_, meshes_, tl_.pose(tl_.start + static_cast<double>(samples_.size()) * step_), contact_height_).feet);
  std::vector<std::vector<Eigen::Vector3d>> traces(m_.legs.size());
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t l = 0; l < traces.size() && l < samples_[i].size(); ++l) traces[l].push_back(samples_[i][l]);
  for (std::size_t l = 0; l < traces.size() && l < at_t.feet.size(); ++l) traces[l].push_back(at_t.feet[l]);
  return traces;
}

Scene scene_at(const model::Model& m, const mesh::RobotMeshes& meshes, const Timeline& tl, double t, const dsl::OverlayConfig& ov,
               double trace_step) {
  FootTraces traces(m, meshes, tl, trace_step, ov.contact_height.si);
  return scene_at(m, meshes, tl, t, ov, traces);
}

Scene scene_at(const model::Model& m, const mesh::RobotMeshes& meshes, const Timeline& tl, double t, const dsl::OverlayConfig& ov,
               FootTraces& traces) {
  Scene s;
  s.robot = place_robot(m, meshes, tl.pose(t), ov.contact_height.si);
  if (ov.foot_traces && t > tl.start) s.overlays.traces = traces.until(t, s.robot);
  std::vector<Eigen::Vector3d> on_ground;
  for (std::size_t l = 0; l < s.robot.feet.size(); ++l)
    if (s.robot.in_contact[l]) on_ground.emplace_back(s.robot.feet[l].x(), s.robot.feet[l].y(), 0.0);
  if (ov.contact_markers) s.overlays.contacts = on_ground;
  if (ov.support_polygon) s.overlays.support_polygon = support_polygon(on_ground);
  if (ov.time_label) s.overlays.label = fmt::format("t = {:.3f} s", t);
  return s;
}

}  // namespace blaberus::render
