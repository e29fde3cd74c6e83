#include "gltf/robot_rig.h"

namespace blaberus::gltf {
namespace {

bool left(const model::LegModel& leg) { return leg.side == model::Side::Left; }

// M R_axis(a) M for the y mirror M: the same rotation about y, the opposite about x and z.
double conjugated(const model::LegModel& leg, model::Axis axis, double angle) {
  return left(leg) && axis != model::Axis::Y ? -angle : angle;
}

Eigen::Quaterniond quat(model::Axis axis, double angle) { return Eigen::Quaterniond(model::rotation(axis, angle)); }

// Walks one leg's chain, keeping the transform from the last joint node's frame (or the leg
// node's) to where the chain has got: fixed rotations and link vectors fold into it, a joint
// starts a new node there, a segment is a leaf there.
class LegBuilder {
 public:
  LegBuilder(Rig& rig, const model::LegModel& leg, int leg_node) : rig_(rig), leg_(leg), parent_(leg_node) {
    mirror_ = kinematics::side_mirror(leg);
  }

  void rotation(const model::Rotation& r) {
    if (r.joint < 0) {
      r_ = r_ * quat(r.axis, conjugated(leg_, r.axis, r.angle));
      return;
    }
    RigNode n;
    n.name = leg_.name + "_" + leg_.joints[static_cast<std::size_t>(r.joint)];
    n.parent = parent_;
    n.translation = p_;
    n.rotation = r_;
    n.leg = leg_.index;
    n.joint = r.joint;
    n.axis = r.axis;
    n.offset = r.angle;
    parent_ = push(std::move(n));
    p_.setZero();
    r_.setIdentity();
  }
  void segment(kinematics::Segment s) {
    RigNode n;
    n.name = leg_.name + "_" + kinematics::segment_name(s);
    n.parent = parent_;
    n.translation = p_;
    n.rotation = r_;
    n.leg = leg_.index;
    n.segment = s;
    push(std::move(n));
  }
  void move(const Eigen::Vector3d& v) { p_ += r_ * (mirror_ * v); }

 private:
  int push(RigNode n) {
    rig_.nodes.push_back(std::move(n));
    return static_cast<int>(rig_.nodes.size()) - 1;
  }
  Rig& rig_;
  const model::LegModel& leg_;
  int parent_;
  Eigen::Matrix3d mirror_;
  Eigen::Vector3d p_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond r_ = Eigen::Quaterniond::Identity();
};

}  // namespace

Rig build_rig(const model::Model& m) {
  using kinematics::Segment;
  Rig rig;
  RigNode body;
  body.name = "body";
  rig.nodes.push_back(body);
  for (const auto& leg : m.legs) {
    RigNode ln;
    ln.name = leg.name;
    ln.parent = 0;
    ln.translation = leg.attachment;
    ln.leg = leg.index;
    rig.nodes.push_back(ln);
    LegBuilder b(rig, leg, static_cast<int>(rig.nodes.size()) - 1);
    // The chain of kinematics::segment_frames, step by step.
    bool gamma_done = !kinematics::has_segment(leg, Segment::GammaLink);
    for (const auto& r : leg.c01) {
      b.rotation(r);
      if (!gamma_done && r.joint >= 0) {
        b.segment(Segment::GammaLink);
        gamma_done = true;
      }
    }
    b.segment(Segment::CoxaI);
    b.move(leg.l1);
    for (const auto& r : leg.c12) b.rotation(r);
    b.segment(Segment::CoxaII);
    b.move(leg.l2);
    b.rotation({model::Axis::Z, leg.dof() - 2, 0.0});
    b.segment(Segment::Femur);
    b.move(leg.l3);
    b.rotation({model::Axis::Z, leg.dof() - 1, 0.0});
    b.segment(Segment::Tibia);
    b.move(leg.l4);
    if (leg.has_tarsus()) {
      b.segment(Segment::Tarsus);
      b.move(leg.l5);
    }
    b.segment(Segment::Foot);
  }
  return rig;
}

Eigen::Quaterniond joint_rotation(const model::Model& m, const RigNode& n, double q) {
  const auto& leg = m.legs[static_cast<std::size_t>(n.leg)];
  // The right-side chain's angle (the sign rule), then conjugated for a left leg.
  const double right = leg.mirror_sign[static_cast<std::size_t>(n.joint)] * q + n.offset;
  return (n.rotation * quat(n.axis, conjugated(leg, n.axis, right))).normalized();
}

Eigen::Affine3d mesh_to_rig_segment(const model::LegModel& leg, const Eigen::Affine3d& offset) {
  Eigen::Affine3d mirror = Eigen::Affine3d::Identity();
  mirror.linear() = kinematics::side_mirror(leg);
  return mirror * offset;
}

}  // namespace blaberus::gltf
