#include "model/model.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "common/errors.h"
#include "common/hash.h"

namespace blaberus::model {

Matrix3d rotation(Axis axis, double a) {
  const double c = std::cos(a), s = std::sin(a);
  Matrix3d r;
  switch (axis) {
    case Axis::X: r << 1, 0, 0, 0, c, -s, 0, s, c; break;
    case Axis::Y: r << c, 0, s, 0, 1, 0, -s, 0, c; break;
    case Axis::Z: r << c, -s, 0, s, c, 0, 0, 0, 1; break;
  }
  return r;
}

int LegModel::joint_index(const std::string& n) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i] == n) return static_cast<int>(i);
  return -1;
}

int Model::joint_count() const {
  int n = 0;
  for (const auto& l : legs) n += l.dof();
  return n;
}

const LegModel* Model::find_leg(const std::string& n) const {
  for (const auto& l : legs)
    if (l.name == n) return &l;
  return nullptr;
}

const LegModel& Model::leg(const std::string& n) const {
  if (const auto* l = find_leg(n)) return *l;
  throw InputError(fmt::format("unknown leg '{}'; legs are RF, RM, RR, LF, LM, LR", n));
}

namespace {

const char* leg_type_of(const std::string& leg) {
  switch (leg[1]) {
    case 'F': return "front";
    case 'M': return "middle";
    default: return "rear";
  }
}

Vector3d vec(const dsl::Vec3L& v) { return {v[0].si, v[1].si, v[2].si}; }

struct Compiler {
  const dsl::RobotConfig& cfg;
  const dsl::SourceMap* sources;
  std::vector<Diagnostic> diags;

  SourceLoc loc(const std::string& path) const { return sources ? dsl::nearest_source(*sources, path) : SourceLoc{}; }
  void error(const std::string& path, std::string msg, std::string hint = {}) {
    diags.push_back({loc(path), path, std::move(msg), std::move(hint)});
  }

  std::vector<Rotation> rotations(const std::vector<dsl::RotationConfig>& rs, const std::string& path,
                                  std::vector<std::string>& joints, std::vector<Axis>& axes) {
    std::vector<Rotation> out;
    for (std::size_t i = 0; i < rs.size(); ++i) {
      const auto& r = rs[i];
      const std::string p = fmt::format("{}[{}]", path, i);
      Rotation rot{r.axis, -1, 0.0};
      if (!r.joint.empty() && r.angle) error(p, "a rotation is either a joint or a fixed angle, not both");
      else if (r.joint.empty() && !r.angle) error(p, "a rotation needs a joint name or a fixed angle");
      if (!r.joint.empty()) {
        for (const auto& j : joints)
          if (j == r.joint) error(p + ".joint", "joint '" + r.joint + "' appears twice in this leg");
        rot.joint = static_cast<int>(joints.size());
        joints.push_back(r.joint);
        axes.push_back(r.axis);
      } else if (r.angle) {
        rot.angle = r.angle->si;
      }
      out.push_back(rot);
    }
    return out;
  }

  LegModel leg(const std::string& name, int index, const std::string& rom_set) {
    LegModel leg;
    leg.name = name;
    leg.index = index;
    leg.type = leg_type_of(name);
    leg.side = name[0] == 'R' ? Side::Right : Side::Left;
    const std::string tp = "robot.legs." + leg.type;
    auto it = cfg.legs.find(leg.type);
    if (it == cfg.legs.end()) {
      error("robot.legs", "leg type '" + leg.type + "' is not described", "the robot needs front, middle and rear");
      return leg;
    }
    const auto& t = it->second;
    leg.c01 = rotations(t.coxa_I_rotations, tp + ".coxa_I_rotations", leg.joints, leg.joint_axis);
    leg.c12 = rotations(t.coxa_II_rotations, tp + ".coxa_II_rotations", leg.joints, leg.joint_axis);
    leg.joints.insert(leg.joints.end(), {"cf", "ft"});
    leg.joint_axis.insert(leg.joint_axis.end(), {Axis::Z, Axis::Z});

    leg.l1 = vec(t.coxa_I);
    leg.coxa_inclination = std::atan2(-leg.l1.x(), -leg.l1.y());
    if (t.coxa_inclination) {
      // Keep |l1| and its height; turn it in the top view to the requested inclination.
      const double r = std::hypot(leg.l1.x(), leg.l1.y());
      leg.coxa_inclination = t.coxa_inclination->si;
      leg.l1.x() = -r * std::sin(leg.coxa_inclination);
      leg.l1.y() = -r * std::cos(leg.coxa_inclination);
    }
    if (t.gamma_zero == dsl::GammaZero::LateralAxis) {
      for (auto& r : leg.c01)
        if (r.joint >= 0 && leg.joints[static_cast<std::size_t>(r.joint)] == "gamma") r.angle = leg.coxa_inclination;
    }
    leg.l2 = vec(t.coxa_II);
    if (leg.l2.norm() <= 0.0) error(tp + ".coxa_II", "coxa II has zero length");
    const Vector3d d2 = leg.l2.normalized();
    leg.l3 = t.femur.si * Vector3d(-d2.y(), d2.x(), d2.z());  // Rz(+90 deg) d2: perpendicular to coxa II
    leg.l4 = t.tibia.si * d2;                                  // perpendicular to the femur
    if (t.tarsus) {
      // Straight on from the tibia, turned about the FT (z) axis by its angle.
      leg.l5 = t.tarsus->length.si * (rotation(Axis::Z, t.tarsus->angle.si) * d2);
      leg.tarsus_mass = t.tarsus->mass.si;
    }
    if (t.table_lengths) {
      const double tab[4] = {(*t.table_lengths)[0].si, (*t.table_lengths)[1].si, (*t.table_lengths)[2].si,
                             (*t.table_lengths)[3].si};
      const double got[4] = {leg.l1.norm(), leg.l2.norm(), leg.l3.norm(), leg.l4.norm()};
      for (int i = 0; i < 4; ++i) {
        // 0.005 in: the seed prints lengths to three decimals.
        if (std::abs(tab[i] - got[i]) > 0.005 * 0.0254)
          error(fmt::format("{}.table_lengths[{}]", tp, i),
                fmt::format("L{} is {:.4f} in in the table but the vectors give {:.4f} in", i + 1, tab[i] / 0.0254,
                            got[i] / 0.0254),
                "correct the vector or the table length");
      }
    }
    leg.attachment = vec(t.attachment);
    const bool left = leg.side == Side::Left;
    if (left) leg.attachment.y() = -leg.attachment.y();
    for (const Axis a : leg.joint_axis) leg.mirror_sign.push_back(left && a != Axis::Y ? -1 : 1);

    for (const auto& [sname, s] : t.segments) {
      SegmentMass m;
      m.name = sname;
      m.mass = s.mass.si;
      m.has_inertia = s.inertia.has_value();
      if (s.inertia) {
        const auto& I = *s.inertia;
        m.inertia << I.xx.si, I.xy.si, I.xz.si, I.xy.si, I.yy.si, I.yz.si, I.xz.si, I.yz.si, I.zz.si;
      }
      m.joint = s.joint;
      if (!m.joint.empty() && std::find(leg.joints.begin(), leg.joints.end(), m.joint) == leg.joints.end())
        error(tp + ".segments." + sname + ".joint", "leg type " + leg.type + " has no joint '" + m.joint + "'", "name one of its joints");
      if (s.com) {
        m.has_com = true;
        m.com = vec(*s.com);
      }
      leg.segments.push_back(m);
    }

    const std::string rp = "robot.rom." + rom_set + "." + name;
    const auto& set = cfg.rom.at(rom_set);
    auto lr = set.find(name);
    if (lr == set.end()) {
      error("robot.rom." + rom_set, "ROM set '" + rom_set + "' has no entry for leg " + name);
      return leg;
    }
    for (const auto& j : leg.joints) {
      auto jr = lr->second.find(j);
      if (jr == lr->second.end()) {
        error(rp, "ROM set '" + rom_set + "' gives no range for joint " + name + "." + j);
        leg.rom.push_back({});
        continue;
      }
      const double lo = jr->second[0].si, hi = jr->second[1].si;
      if (lo > hi) error(rp + "." + j, "range minimum is above its maximum", "write [min, max]");
      leg.rom.push_back({lo, hi});
    }
    for (const auto& [j, r] : lr->second)
      if (leg.joint_index(j) < 0) error(rp + "." + j, "leg " + name + " has no joint '" + j + "'");
    return leg;
  }
};

// The leg's own chain: link vectors, fixed and joint rotations, joint names and ROM.
void hash_chain(Fnv1a64& h, const LegModel& l) {
  for (const auto* v : {&l.l1, &l.l2, &l.l3, &l.l4})
    for (int i = 0; i < 3; ++i) h.add((*v)(i));
  // Only a leg with a tarsus hashes it, so legs without one keep their fingerprints.
  if (l.has_tarsus())
    for (int i = 0; i < 3; ++i) h.add(l.l5(i));
  for (const auto* rs : {&l.c01, &l.c12})
    for (const auto& r : *rs) {
      h.add(std::string(1, "xyz"[static_cast<int>(r.axis)]));
      h.add(static_cast<double>(r.joint));
      h.add(r.angle);
    }
  for (std::size_t j = 0; j < l.joints.size(); ++j) {
    h.add(l.joints[j]);
    h.add(l.rom[j].min);
    h.add(l.rom[j].max);
  }
}

std::string fingerprint(const Model& m) {
  Fnv1a64 h;
  h.add(kAngleConventionId);
  h.add(m.rom_set);
  for (const auto& l : m.legs) {
    h.add(l.name);
    for (int i = 0; i < 3; ++i) h.add(l.attachment(i));
    hash_chain(h, l);
  }
  return h.hex();
}

}  // namespace

std::string leg_fingerprint(const LegModel& leg) {
  Fnv1a64 h;
  h.add(kAngleConventionId);
  h.add(leg.type);
  hash_chain(h, leg);
  return h.hex();
}

Model compile_model(const dsl::RobotConfig& cfg, const std::string& rom_set, const dsl::SourceMap* sources,
                    const std::string& rom_key) {
  Compiler c{cfg, sources, {}};
  Model m;
  m.name = cfg.name;
  m.body_length = cfg.body.length.si;
  m.body_width = cfg.body.width.si;
  m.body_height = cfg.body.height.si;
  m.total_mass = cfg.body.total_mass.si;
  if (cfg.body.com) m.body_com = vec(*cfg.body.com);
  m.rom_set = rom_set.empty() ? cfg.default_rom : rom_set;
  for (const auto& [k, v] : cfg.rom) m.rom_sets.push_back(k);
  if (!cfg.rom.count(m.rom_set)) {
    std::string known;
    for (const auto& k : m.rom_sets) known += (known.empty() ? "" : ", ") + k;
    c.error(rom_set.empty() ? "robot.default_rom" : (rom_key.empty() ? "rom" : rom_key), "no ROM set named '" + m.rom_set + "'", "sets in the robot file: " + known);
    throw InputError(std::move(c.diags));
  }
  int first = 0;
  for (int i = 0; i < static_cast<int>(kLegOrder.size()); ++i) {
    LegModel l = c.leg(kLegOrder[static_cast<std::size_t>(i)], i, m.rom_set);
    l.first_joint = first;
    first += l.dof();
    m.legs.push_back(std::move(l));
  }
  if (!c.diags.empty()) throw InputError(std::move(c.diags));
  m.fingerprint = fingerprint(m);
  return m;
}

}  // namespace blaberus::model
