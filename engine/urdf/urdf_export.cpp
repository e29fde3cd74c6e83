#include "urdf/urdf_export.h"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "common/xml_escape.h"
#include "kinematics/segment_frames.h"

namespace blaberus::urdf {
namespace {

using kinematics::Segment;


std::string origin(const Eigen::Affine3d& t) {
  const Eigen::Vector3d p = t.translation();
  const Eigen::Vector3d ypr = t.rotation().eulerAngles(2, 1, 0);  // R = Rz(yaw) Ry(pitch) Rx(roll)
  return fmt::format(R"(<origin xyz="{:.9g} {:.9g} {:.9g}" rpy="{:.9g} {:.9g} {:.9g}"/>)", p.x(), p.y(), p.z(), ypr[2], ypr[1], ypr[0]);
}

Eigen::Affine3d translation(const Eigen::Vector3d& v) {
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  t.translation() = v;
  return t;
}

Eigen::Affine3d rotation(model::Axis a, double angle) {
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  t.linear() = model::rotation(a, angle);
  return t;
}

// A chain step in the leg's own (left legs: mirrored) coordinates.
struct Step {
  enum Kind { Move, Turn, Joint, Mark } kind;
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  model::Axis axis = model::Axis::Z;
  double angle = 0.0;  // fixed angle, or the joint's offset
  int joint = -1;
  Segment segment = Segment::Foot;
  Eigen::Vector3d length = Eigen::Vector3d::Zero();  // Mark: the segment vector
};

// Left legs: p_left = M p_right with M the y mirror. M R_axis(a) M = R_axis(-a) for x and z,
// R_y(a) for y, and the sign rule makes the left joint angle the mirrored right one, so the
// left chain is the right chain with mirrored vectors and negated x/z fixed angles, driven by
// the leg's own angles: a proper rigid chain URDF can hold.
std::vector<Step> chain(const model::LegModel& leg) {
  const bool left = leg.side == model::Side::Left;
  const Eigen::Matrix3d m = kinematics::side_mirror(leg);
  auto conj = [&](model::Axis a, double angle) { return left && a != model::Axis::Y ? -angle : angle; };
  std::vector<Step> s;
  auto rot = [&](const model::Rotation& r) {
    Step st{r.joint >= 0 ? Step::Joint : Step::Turn};
    st.axis = r.axis;
    st.angle = conj(r.axis, r.angle);
    st.joint = r.joint;
    s.push_back(st);
  };
  auto mark = [&](Segment seg, const Eigen::Vector3d& len) {
    Step st{Step::Mark};
    st.segment = seg;
    st.length = m * len;
    s.push_back(st);
  };
  auto move = [&](const Eigen::Vector3d& v) {
    Step st{Step::Move};
    st.v = m * v;
    s.push_back(st);
  };
  bool gamma = !kinematics::has_segment(leg, Segment::GammaLink);
  for (const auto& r : leg.c01) {
    rot(r);
    if (!gamma && r.joint >= 0) {
      mark(Segment::GammaLink, Eigen::Vector3d::Zero());
      gamma = true;
    }
  }
  mark(Segment::CoxaI, leg.l1);
  move(leg.l1);
  for (const auto& r : leg.c12) rot(r);
  mark(Segment::CoxaII, leg.l2);
  move(leg.l2);
  rot({model::Axis::Z, leg.dof() - 2, 0.0});
  mark(Segment::Femur, leg.l3);
  move(leg.l3);
  rot({model::Axis::Z, leg.dof() - 1, 0.0});
  mark(Segment::Tibia, leg.l4);
  move(leg.l4);
  if (leg.has_tarsus()) {
    mark(Segment::Tarsus, leg.l5);
    move(leg.l5);
  }
  mark(Segment::Foot, Eigen::Vector3d::Zero());
  return s;
}

const model::SegmentMass* mass_of(const model::LegModel& leg, Segment s, bool has_coxa_II_link) {
  auto find = [&](const char* n) -> const model::SegmentMass* {
    for (const auto& sm : leg.segments)
      if (sm.name == n) return &sm;
    return nullptr;
  };
  switch (s) {
    case Segment::GammaLink: return find("gamma");
    case Segment::CoxaI: return has_coxa_II_link ? find("beta") : find("coxa");
    case Segment::CoxaII: return find("coxa");
    case Segment::Femur: return find("femur");
    case Segment::Tibia: return find("tibia");
    case Segment::Tarsus:  // its mass is the leg's tarsus_mass (export_urdf)
    case Segment::Foot: return nullptr;
  }
  return nullptr;
}

struct LinkText {
  std::string name;
  std::vector<std::string> geometry;       // <visual> and <collision> elements
  std::vector<std::pair<Eigen::Vector3d, double>> pieces;  // segment midpoint, length
  std::optional<Segment> first;
  Eigen::Vector3d axis_of_first = Eigen::Vector3d::UnitX();
};

std::string inertial(const model::SegmentMass* sm, const LinkText& l) {
  if (!sm || sm->mass <= 0) return "";
  // Centre of mass: the middle of the link's segments, length-weighted (the seed gives none).
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  double total = 0;
  Eigen::Vector3d dir = Eigen::Vector3d::UnitX();
  double longest = 0;
  for (const auto& [mid, len] : l.pieces) {
    com += mid * len;
    total += len;
    if (len > longest) {
      longest = len;
      dir = mid.normalized();
    }
  }
  if (total > 0) com /= total;
  Eigen::Matrix3d i = sm->inertia;
  if (!sm->has_inertia) {
    // A thin rod along the segment, plus a small floor so the tensor stays positive definite.
    const double rod = sm->mass * total * total / 12.0;
    i = rod * (Eigen::Matrix3d::Identity() - dir * dir.transpose()) + 1e-7 * Eigen::Matrix3d::Identity();
  }
  return fmt::format(
      "    <inertial>\n      <origin xyz=\"{:.9g} {:.9g} {:.9g}\" rpy=\"0 0 0\"/>\n      <mass value=\"{:.9g}\"/>\n"
      "      <inertia ixx=\"{:.9g}\" ixy=\"{:.9g}\" ixz=\"{:.9g}\" iyy=\"{:.9g}\" iyz=\"{:.9g}\" izz=\"{:.9g}\"/>\n    </inertial>\n",
      com.x(), com.y(), com.z(), sm->mass, i(0, 0), i(0, 1), i(0, 2), i(1, 1), i(1, 2), i(2, 2));
}

std::string mesh_uri(const mesh::SegmentMesh& s, const UrdfOptions& o) {
  if (!o.mesh_prefix.empty()) return o.mesh_prefix + s.file.filename().string();
  return "file://" + s.file.string();
}

// <visual> and <collision> of a segment whose frame sits at `at` in the link.
void add_geometry(LinkText& l, const std::string& tag, const mesh::SegmentMesh* s, const Eigen::Affine3d& at, Segment seg,
                  const Eigen::Vector3d& len, bool left, const UrdfOptions& o) {
  std::string geom;
  Eigen::Affine3d place = at;
  if (s && !s->file.empty()) {
    const Eigen::Matrix3d m = left ? Eigen::Vector3d(1, -1, 1).asDiagonal().toDenseMatrix() : Eigen::Matrix3d::Identity();
    Eigen::Affine3d off = Eigen::Affine3d::Identity();
    off.linear() = m * s->offset.linear() * m;
    off.translation() = m * s->offset.translation();
    place = at * off;
    geom = fmt::format(R"(<mesh filename="{}" scale="{:.9g} {:.9g} {:.9g}"/>)", xml_escape(mesh_uri(*s, o)), s->unit,
                       left ? -s->unit : s->unit, s->unit);
  } else if (seg == Segment::Foot) {
    geom = fmt::format(R"(<sphere radius="{:.9g}"/>)", 0.0254 * 0.4);
  } else if (seg == Segment::GammaLink || len.norm() < 1e-9) {
    geom = fmt::format(R"(<cylinder radius="{:.9g}" length="{:.9g}"/>)", 0.0254 * 0.55, 0.0254 * 0.7);
  } else {
    // URDF cylinders run along z, centred: turn z onto the segment and move to its middle.
    Eigen::Affine3d c = Eigen::Affine3d::Identity();
    c.translation() = 0.5 * len;
    c.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), len).toRotationMatrix();
    place = at * c;
    const double r = seg == Segment::Tibia ? 0.28 : seg == Segment::Femur ? 0.36 : 0.40;
    geom = fmt::format(R"(<cylinder radius="{:.9g}" length="{:.9g}"/>)", 0.0254 * r, len.norm());
  }
  const auto col = s ? s->colour : mesh::default_colour(seg);
  l.geometry.push_back(fmt::format("    <visual>\n      {}\n      <geometry>{}</geometry>\n"
                                   "      <material name=\"{}\"><color rgba=\"{:.4g} {:.4g} {:.4g} 1\"/></material>\n    </visual>\n"
                                   "    <collision>\n      {}\n      <geometry>{}</geometry>\n    </collision>\n",
                                   origin(place), geom, xml_escape(tag), col[0], col[1], col[2], origin(place), geom));
}

std::string link_xml(const LinkText& l, const std::string& inert) {
  std::string s = fmt::format("  <link name=\"{}\">\n", xml_escape(l.name));
  s += inert;
  for (const auto& g : l.geometry) s += g;
  return s + "  </link>\n";
}

}  // namespace

std::string export_urdf(const model::Model& m, const mesh::RobotMeshes& meshes, const UrdfOptions& opt) {
  std::string links, joints;
  // The body: what the legs' segment masses leave of the total, as a box of the body's size.
  double legs_mass = 0;
  for (const auto& leg : m.legs) {
    for (const auto& s : leg.segments) legs_mass += s.mass;
    legs_mass += leg.tarsus_mass;
  }
  {
    LinkText body;
    body.name = "base_link";
    const auto box = meshes.body.mesh->bounds();
    if (!meshes.body.file.empty()) {
      body.geometry.push_back(fmt::format(
          "    <visual>\n      {}\n      <geometry><mesh filename=\"{}\" scale=\"{:.9g} {:.9g} {:.9g}\"/></geometry>\n"
          "      <material name=\"body\"><color rgba=\"{:.4g} {:.4g} {:.4g} 1\"/></material>\n    </visual>\n"
          "    <collision>\n      {}\n      <geometry><mesh filename=\"{}\" scale=\"{:.9g} {:.9g} {:.9g}\"/></geometry>\n    </collision>\n",
          origin(meshes.body.offset), xml_escape(mesh_uri(meshes.body, opt)), meshes.body.unit, meshes.body.unit, meshes.body.unit,
          meshes.body.colour[0], meshes.body.colour[1], meshes.body.colour[2], origin(meshes.body.offset),
          xml_escape(mesh_uri(meshes.body, opt)), meshes.body.unit, meshes.body.unit, meshes.body.unit));
    } else {
      const Eigen::Vector3d c = box.center(), d = box.sizes();
      body.geometry.push_back(fmt::format(
          "    <visual>\n      <origin xyz=\"{:.9g} {:.9g} {:.9g}\" rpy=\"0 0 0\"/>\n      <geometry><box size=\"{:.9g} {:.9g} {:.9g}\"/></geometry>\n"
          "      <material name=\"body\"><color rgba=\"0.35 0.37 0.42 1\"/></material>\n    </visual>\n",
          c.x(), c.y(), c.z(), d.x(), d.y(), d.z()));
    }
    std::string inert;
    const double mb = m.total_mass - legs_mass;
    if (mb > 0) {
      const Eigen::Vector3d d = box.sizes();
      // At the body's own centre of mass (body.com; over the rear legs on Robot V), as the Bullet plant has it.
      const Eigen::Vector3d c = m.body_com;
      inert = fmt::format(
          "    <inertial>\n      <origin xyz=\"{:.9g} {:.9g} {:.9g}\" rpy=\"0 0 0\"/>\n      <mass value=\"{:.9g}\"/>\n"
          "      <inertia ixx=\"{:.9g}\" ixy=\"0\" ixz=\"0\" iyy=\"{:.9g}\" iyz=\"0\" izz=\"{:.9g}\"/>\n    </inertial>\n",
          c.x(), c.y(), c.z(), mb, mb * (d.y() * d.y() + d.z() * d.z()) / 12, mb * (d.x() * d.x() + d.z() * d.z()) / 12, mb * (d.x() * d.x() + d.y() * d.y()) / 12);
    }
    links += link_xml(body, inert);
  }

  for (const auto& leg : m.legs) {
    const bool left = leg.side == model::Side::Left;
    const auto steps = chain(leg);
    const bool has_coxa_II_link = [&] {
      for (const auto& r : leg.c12)
        if (r.joint >= 0) return true;
      return false;
    }();
    // The child link of each joint is named after the next segment that starts in it.
    auto next_segment = [&](std::size_t from) {
      for (std::size_t k = from; k < steps.size(); ++k)
        if (steps[k].kind == Step::Mark) return steps[k].segment;
      return Segment::Foot;
    };
    LinkText cur;
    cur.name = "base_link";
    bool cur_is_body = true;
    Eigen::Affine3d t = translation(leg.attachment);
    std::optional<Segment> cur_mass_segment;
    model::SegmentMass tarsus;
    tarsus.name = "tarsus";
    tarsus.mass = leg.tarsus_mass;
    auto flush = [&]() {
      if (cur_is_body) return;
      const model::SegmentMass* sm = cur_mass_segment == Segment::Tarsus ? &tarsus
                                     : cur_mass_segment                  ? mass_of(leg, *cur_mass_segment, has_coxa_II_link)
                                                                         : nullptr;
      links += link_xml(cur, inertial(sm, cur));
    };
    for (std::size_t k = 0; k < steps.size(); ++k) {
      const Step& s = steps[k];
      switch (s.kind) {
        case Step::Move: t = t * translation(s.v); break;
        case Step::Turn: t = t * rotation(s.axis, s.angle); break;
        case Step::Joint: {
          const Segment child_seg = next_segment(k + 1);
          const std::string child = leg.name + "_" + kinematics::segment_name(child_seg);
          const auto& rom = leg.rom[static_cast<std::size_t>(s.joint)];
          const Eigen::Vector3d axis = Eigen::Vector3d::Unit(static_cast<int>(s.axis));
          joints += fmt::format(
              "  <joint name=\"{}_{}\" type=\"revolute\">\n    <parent link=\"{}\"/>\n    <child link=\"{}\"/>\n    {}\n"
              "    <axis xyz=\"{:g} {:g} {:g}\"/>\n    <limit lower=\"{:.9g}\" upper=\"{:.9g}\" effort=\"{:g}\" velocity=\"{:g}\"/>\n  </joint>\n",
              leg.name, leg.joints[static_cast<std::size_t>(s.joint)], xml_escape(cur.name), child, origin(t * rotation(s.axis, s.angle)),
              axis.x(), axis.y(), axis.z(), rom.min, rom.max, opt.effort, opt.velocity);
          flush();
          cur = LinkText{};
          cur.name = child;
          cur_is_body = false;
          cur_mass_segment = child_seg;
          t = Eigen::Affine3d::Identity();
          break;
        }
        case Step::Mark: {
          if (s.segment == Segment::Foot || s.segment == Segment::Tarsus) {
            // Rigid with the tibia: a fixed joint to a link of its own (the tarsus carries its mass).
            const char* part = kinematics::segment_name(s.segment);
            joints += fmt::format(
                "  <joint name=\"{}_{}_joint\" type=\"fixed\">\n    <parent link=\"{}\"/>\n    <child link=\"{}_{}\"/>\n    {}\n  </joint>\n",
                leg.name, part, xml_escape(cur.name), leg.name, part, origin(t));
            flush();
            cur = LinkText{};
            cur.name = leg.name + "_" + part;
            cur_is_body = false;
            if (s.segment == Segment::Tarsus)
              cur_mass_segment = Segment::Tarsus;
            else
              cur_mass_segment.reset();
            t = Eigen::Affine3d::Identity();
          }
          const auto* sm = meshes.find(leg.type, s.segment);
          add_geometry(cur, leg.name + "_" + kinematics::segment_name(s.segment), sm, t, s.segment, s.length, left, opt);
          cur.pieces.emplace_back((t * (0.5 * s.length)), s.length.norm());
          break;
        }
      }
    }
    flush();
  }
  return fmt::format("<?xml version=\"1.0\"?>\n<!-- {} exported by blaberus from the robot file; model {} -->\n<robot name=\"{}\">\n{}{}</robot>\n",
                     xml_escape(m.name), m.fingerprint, xml_escape(m.name), links, joints);
}

}  // namespace blaberus::urdf
