#include "sim/static_balance.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "kinematics/forward.h"

namespace blaberus::sim {

using Eigen::Vector2d;
using Eigen::Vector3d;

Vector3d robot_com(const model::Model& model, const RobotDynamics& rd, const std::vector<double>& q) {
  return robot_com(rd, place_links(model, rd, q));
}

Vector3d robot_com(const RobotDynamics& rd, const std::vector<LinkPlacement>& placed) {
  Vector3d c = rd.body_mass * rd.body_com;
  for (std::size_t i = 0; i < rd.links.size(); ++i) c += rd.links[i].mass * placed[i].com;
  return c / rd.total_mass();
}

std::vector<Vector3d> feet_in_body(const model::Model& model, const std::vector<double>& q) {
  std::vector<Vector3d> feet;
  for (const auto& leg : model.legs) {
    std::vector<double> ql(q.begin() + leg.first_joint, q.begin() + leg.first_joint + leg.dof());
    feet.push_back(kinematics::forward_kinematics(leg, ql).body_frame[4]);
  }
  return feet;
}

double support_margin(const std::vector<Vector2d>& support, const Vector2d& p) {
  if (support.size() < 3) return -std::numeric_limits<double>::infinity();
  // Andrew's monotone chain: the hull counter-clockwise.
  std::vector<Vector2d> pts = support;
  std::sort(pts.begin(), pts.end(), [](const Vector2d& a, const Vector2d& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  auto cross = [](const Vector2d& o, const Vector2d& a, const Vector2d& b) { return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x(); };
  std::vector<Vector2d> hull(2 * pts.size());
  std::size_t k = 0;
  for (const auto& pt : pts) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pt) <= 0) --k;
    hull[k++] = pt;
  }
  for (std::size_t i = pts.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);
  if (hull.size() < 3) return -std::numeric_limits<double>::infinity();
  // Inside a convex polygon the margin is the smallest distance to an edge's line; outside, the
  // distance to the nearest edge segment, negated.
  double inside = std::numeric_limits<double>::infinity(), outside = std::numeric_limits<double>::infinity();
  bool in = true;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Vector2d& a = hull[i];
    const Vector2d& b = hull[(i + 1) % hull.size()];
    const Vector2d e = b - a;
    const double side = cross(a, b, p) / e.norm();  // > 0: left of the edge, inside for a CCW hull
    if (side < 0) in = false;
    inside = std::min(inside, side);
    const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    outside = std::min(outside, (a + t * e - p).norm());
  }
  return in ? inside : -outside;
}

std::vector<TripodMargin> tripod_margins(const model::Model& model, const RobotDynamics& rd, const std::vector<double>& q) {
  const Vector3d com = robot_com(model, rd, q);
  const auto feet = feet_in_body(model, q);
  std::vector<TripodMargin> out;
  for (const auto& tripod : {std::array{"RF", "LM", "RR"}, std::array{"LF", "RM", "LR"}}) {
    std::vector<Vector2d> support;
    std::string names;
    for (const char* leg : tripod)
      if (const auto* l = model.find_leg(leg)) {
        support.push_back(feet[static_cast<std::size_t>(l->index)].head<2>());
        names += (names.empty() ? "" : " ") + std::string(leg);
      }
    out.push_back({names, support_margin(support, com.head<2>())});
  }
  return out;
}

}  // namespace blaberus::sim
