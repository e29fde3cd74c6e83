#include "sim/robot_dynamics.h"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>

#include "common/errors.h"
#include "kinematics/forward.h"
#include "kinematics/segment_frames.h"

namespace blaberus::sim {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using kinematics::Segment;

// Which FK point a joint turns about, and which segment frame turns with it.
struct JointPlace {
  int point = 0;  // into LegPose (bc, coxa_I_end, cf, ft, foot)
  Segment segment = Segment::CoxaI;
};

std::vector<JointPlace> joint_places(const model::LegModel& leg) {
  std::vector<JointPlace> out(static_cast<std::size_t>(leg.dof()));
  int c01_joints = 0;
  for (const auto& r : leg.c01)
    if (r.joint >= 0) {
      out[static_cast<std::size_t>(r.joint)] = {0, c01_joints == 0 && leg.c01.size() > 1 && has_segment(leg, Segment::GammaLink)
                                                       ? Segment::GammaLink
                                                       : Segment::CoxaI};
      ++c01_joints;
    }
  for (const auto& r : leg.c12)
    if (r.joint >= 0) out[static_cast<std::size_t>(r.joint)] = {1, Segment::CoxaII};
  out[static_cast<std::size_t>(leg.dof() - 2)] = {2, Segment::Femur};
  out[static_cast<std::size_t>(leg.dof() - 1)] = {3, Segment::Tibia};
  return out;
}

Eigen::Affine3d frame_of(const model::LegModel& leg, const std::vector<double>& q, Segment s) {
  for (const auto& f : kinematics::segment_frames(leg, q))
    if (f.segment == s) return f.body_from_segment;
  throw RunError("leg " + leg.name + " has no segment " + kinematics::segment_name(s));
}

// The angular velocity of the foot frame per unit rate of joint j, by central differences.
Vector3d joint_axis(const model::LegModel& leg, std::vector<double> q, int j) {
  constexpr double h = 1e-6;
  const auto jj = static_cast<std::size_t>(j);
  const double q0 = q[jj];
  q[jj] = q0 + h;
  const Matrix3d plus = frame_of(leg, q, Segment::Foot).linear();
  q[jj] = q0 - h;
  const Matrix3d minus = frame_of(leg, q, Segment::Foot).linear();
  const Matrix3d w = (plus * minus.transpose() - minus * plus.transpose()) / (4 * h);
  return Vector3d(w(2, 1), w(0, 2), w(1, 0)).normalized();
}

// The inertia tensor of a point mass m at offset d, about the reference point (parallel axes).
Matrix3d shifted(double m, const Vector3d& d) { return m * (d.squaredNorm() * Matrix3d::Identity() - d * d.transpose()); }

Matrix3d rod_inertia(double m, const Vector3d& along) {
  const double r = kRodRadius, len = along.norm();
  if (len < 1e-9) return Matrix3d::Identity() * 0.4 * m * r * r;
  const Vector3d u = along / len;
  const double axial = 0.5 * m * r * r, transverse = m * (3 * r * r + len * len) / 12;
  return transverse * (Matrix3d::Identity() - u * u.transpose()) + axial * u * u.transpose();
}

}  // namespace

double RobotDynamics::total_mass() const {
  double m = body_mass;
  for (const auto& l : links) m += l.mass;
  return m;
}

RobotDynamics robot_dynamics(const model::Model& model, const dsl::SourceMap* sources) {
  const auto at = [&](const std::string& k) { return sources ? dsl::nearest_source(*sources, k) : SourceLoc{}; };
  RobotDynamics rd;
  double leg_mass = 0;
  for (const auto& leg : model.legs) {
    const std::string key = "robot.legs." + leg.type + ".segments";
    const std::vector<double> q0(static_cast<std::size_t>(leg.dof()), 0.0);
    const auto pose = kinematics::forward_kinematics(leg, q0);
    const auto places = joint_places(leg);
    for (int j = 0; j < leg.dof(); ++j) {
      const auto& place = places[static_cast<std::size_t>(j)];
      LinkDynamics l;
      l.name = leg.name + "." + leg.joints[static_cast<std::size_t>(j)];
      l.leg = leg.index;
      l.parent = j == 0 ? -1 : leg.first_joint + j - 1;
      l.pivot = pose.body_frame[static_cast<std::size_t>(place.point)];
      const int end_point = j + 1 < leg.dof() ? places[static_cast<std::size_t>(j + 1)].point : 4;
      l.end = pose.body_frame[static_cast<std::size_t>(end_point)];
      l.tip = l.end;
      // The tibia's link carries a tarsus rigidly: its segment ends where the tarsus starts.
      if (j + 1 == leg.dof() && leg.has_tarsus()) {
        l.has_tarsus = true;
        l.end = frame_of(leg, q0, Segment::Tarsus).translation();
      }
      l.axis = joint_axis(leg, q0, j);
      l.lower = leg.rom[static_cast<std::size_t>(j)].min;
      l.upper = leg.rom[static_cast<std::size_t>(j)].max;

      const model::SegmentMass* seg = nullptr;
      for (const auto& s : leg.segments)
        if (s.joint == leg.joints[static_cast<std::size_t>(j)]) {
          if (seg) throw InputError(at(key), key, fmt::format("segments {} and {} both turn with joint {}", seg->name, s.name, s.joint));
          seg = &s;
        }
      if (!seg)
        throw InputError(at(key), key, fmt::format("no segment turns with joint {} of leg type {}", leg.joints[static_cast<std::size_t>(j)], leg.type),
                         "give the segment that moves with it `joint: " + leg.joints[static_cast<std::size_t>(j)] + "` (and its mass)");
      l.segment = seg->name;
      l.part = kinematics::segment_name(place.segment);
      l.mass = seg->mass;
      if (!(l.mass > 0)) throw InputError(at(key + "." + seg->name), key + "." + seg->name + ".mass", "a moving segment needs a positive mass");
      const Eigen::Affine3d frame = frame_of(leg, q0, place.segment);
      l.com = seg->has_com ? Vector3d(frame * seg->com) : Vector3d(0.5 * (l.pivot + l.end));
      Matrix3d inertia;
      if (seg->has_inertia) {
        inertia = frame.linear() * seg->inertia * frame.linear().transpose();
      } else {
        inertia = rod_inertia(l.mass, l.end - l.pivot);
        l.inertia_assumed = true;
      }
      if (leg.has_tarsus() && j + 1 == leg.dof() && leg.tarsus_mass > 0) {
        // One rigid body of tibia and tarsus: masses add, inertias move to the joint centre.
        const double mt = leg.tarsus_mass, m = l.mass + mt;
        const Vector3d ct = 0.5 * (l.end + l.tip);
        const Vector3d c = (l.mass * l.com + mt * ct) / m;
        inertia = inertia + shifted(l.mass, l.com - c) + rod_inertia(mt, l.tip - l.end) + shifted(mt, ct - c);
        l.mass = m;
        l.com = c;
        l.tarsus_mass = mt;
      }
      const Eigen::SelfAdjointEigenSolver<Matrix3d> eig(inertia);
      l.inertia = eig.eigenvalues();
      l.principal = eig.eigenvectors();
      if (l.principal.determinant() < 0) l.principal.col(2) = -l.principal.col(2);
      const Vector3d& I = l.inertia;
      const double tol = 1e-9 * I.sum();
      if (!(I.minCoeff() > 0) || I(0) > I(1) + I(2) + tol || I(1) > I(0) + I(2) + tol || I(2) > I(0) + I(1) + tol)
        throw InputError(at(key + "." + seg->name), key + "." + seg->name + ".inertia",
                         fmt::format("principal moments {:.4g}, {:.4g}, {:.4g} kg*m^2 are not those of a rigid body", I(0), I(1), I(2)),
                         "each principal moment must be positive and at most the sum of the other two");
      leg_mass += l.mass;
      rd.links.push_back(l);
    }
    rd.feet.push_back({leg.first_joint + leg.dof() - 1, pose.body_frame[4]});
  }
  rd.body_mass = model.total_mass - leg_mass;
  if (!(rd.body_mass > 0))
    throw InputError(at("robot.body.total_mass"), "robot.body.total_mass",
                     fmt::format("the legs weigh {:.3f} kg, more than the whole robot ({:.3f} kg)", leg_mass, model.total_mass));
  const double L = model.body_length, W = model.body_width, H = model.body_height;
  rd.body_half_extents = Vector3d(L, W, H) / 2;
  rd.body_com = model.body_com;
  // The box's inertia, taken about the body's centre of mass wherever body.com puts it.
  rd.body_inertia = rd.body_mass / 12 * Vector3d(W * W + H * H, L * L + H * H, L * L + W * W);
  return rd;
}

std::vector<LinkPlacement> place_links(const model::Model& model, const RobotDynamics& rd, const std::vector<double>& q) {
  std::vector<LinkPlacement> out(rd.links.size());
  for (const auto& leg : model.legs) {
    std::vector<double> ql(q.begin() + leg.first_joint, q.begin() + leg.first_joint + leg.dof());
    const std::vector<double> q0(ql.size(), 0.0);
    const auto pose = kinematics::forward_kinematics(leg, ql);
    const auto places = joint_places(leg);
    for (int j = 0; j < leg.dof(); ++j) {
      const auto& place = places[static_cast<std::size_t>(j)];
      const auto& link = rd.links[static_cast<std::size_t>(leg.first_joint + j)];
      const Eigen::Affine3d moved = frame_of(leg, ql, place.segment) * frame_of(leg, q0, place.segment).inverse();
      auto& p = out[static_cast<std::size_t>(leg.first_joint + j)];
      p.pivot = pose.body_frame[static_cast<std::size_t>(place.point)];
      p.axis = joint_axis(leg, ql, j);
      p.com = moved * link.com;
    }
  }
  return out;
}

}  // namespace blaberus::sim
