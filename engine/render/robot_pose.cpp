#include "render/robot_pose.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "common/errors.h"
#include "common/text.h"
#include "dsl/tree.h"

namespace blaberus::render {

RobotPose zero_pose(const model::Model& m) {
  RobotPose p;
  for (const auto& leg : m.legs) p.q.emplace_back(static_cast<std::size_t>(leg.dof()), 0.0);
  p.contact.assign(m.legs.size(), -1);
  return p;
}

RobotPose rom_mid_pose(const model::Model& m) {
  RobotPose p = zero_pose(m);
  for (std::size_t l = 0; l < m.legs.size(); ++l)
    for (std::size_t j = 0; j < p.q[l].size(); ++j) p.q[l][j] = m.legs[l].rom[j].mid();
  return p;
}

RobotPose pose_from_config(const model::Model& m, const dsl::PoseConfig& c, const dsl::SourceMap& sources, const std::string& file) {
  RobotPose p = zero_pose(m);
  std::vector<Diagnostic> diags;
  auto loc = [&](const std::string& key) {
    auto it = sources.find(key);
    return it != sources.end() ? it->second : SourceLoc{file, 0, 0};
  };
  // Leg types first, then single legs, so "RF" refines "front" whatever the file order.
  for (int pass = 0; pass < 2; ++pass) {
    for (const auto& entry : c.legs) {
      const std::string& name = entry.first;
      const auto& joints = entry.second;
      std::vector<std::size_t> targets;
      for (std::size_t l = 0; l < m.legs.size(); ++l)
        if ((pass == 0 && m.legs[l].type == name) || (pass == 1 && m.legs[l].name == name)) targets.push_back(l);
      const bool is_type = std::any_of(m.legs.begin(), m.legs.end(), [&](const auto& leg) { return leg.type == name; });
      if (targets.empty()) {
        if (pass == 1 && !is_type) {
          std::vector<std::string> known;
          for (const auto& leg : m.legs) known.push_back(leg.name);
          for (const auto& leg : m.legs)
            if (std::find(known.begin(), known.end(), leg.type) == known.end()) known.push_back(leg.type);
          const std::string near = closest_match(name, known);
          diags.push_back({loc("legs." + name), "legs." + name, "no leg or leg type '" + name + "'",
                           near.empty() ? "legs are RF, RM, RR, LF, LM, LR; types front, middle, rear" : "did you mean '" + near + "'?"});
        }
        continue;
      }
      for (const auto& [joint, angle] : joints) {
        for (auto l : targets) {
          const int j = m.legs[l].joint_index(joint);
          if (j < 0) {
            const std::string key = "legs." + name + "." + joint;
            if (l == targets.front())
              diags.push_back({loc(key), key, "leg " + m.legs[l].name + " has no joint '" + joint + "'",
                               "its joints: " + fmt::format("{}", fmt::join(m.legs[l].joints, ", "))});
            continue;
          }
          // A leg type's angles are the right leg's; the left one takes them by the sign rule.
          const double sign = pass == 0 ? m.legs[l].mirror_sign[static_cast<std::size_t>(j)] : 1.0;
          p.q[l][static_cast<std::size_t>(j)] = sign * angle.si;
        }
      }
    }
  }
  if (!diags.empty()) throw InputError(std::move(diags));
  if (c.body_height) {
    p.rest_on_ground = false;
    p.body.translation() = Eigen::Vector3d(0, 0, c.body_height->si);
  }
  return p;
}

RobotPose load_pose(const model::Model& m, const std::filesystem::path& file) {
  const dsl::Node tree = dsl::parse_yaml_file(file);
  dsl::ParseContext ctx;
  dsl::PoseConfig c;
  dsl::read_value(tree, c, "", ctx, {});
  if (!ctx.diags.empty()) throw InputError(std::move(ctx.diags));
  return pose_from_config(m, c, ctx.sources, file.string());
}

namespace {

// Linear interpolation of one recorded column at time t (held at the ends; absent cells skipped).
struct Track {
  std::vector<double> t, v;
  double at(double time) const {
    if (t.empty()) return 0.0;
    if (time <= t.front()) return v.front();
    if (time >= t.back()) return v.back();
    const auto it = std::upper_bound(t.begin(), t.end(), time);
    const std::size_t i = static_cast<std::size_t>(it - t.begin());
    const double a = (time - t[i - 1]) / (t[i] - t[i - 1]);
    return v[i - 1] + a * (v[i] - v[i - 1]);
  }
};

Track track(const record::SignalTable& s, const record::SignalColumn& c) {
  const auto series = s.series(c);
  Track tr;
  for (std::size_t i = 0; i < series.time.size(); ++i)
    if (std::isfinite(series.value[i])) {
      tr.t.push_back(series.time[i]);
      tr.v.push_back(series.value[i]);
    }
  return tr;
}

struct Recorded {
  std::vector<std::vector<std::optional<Track>>> q;  // leg -> joint
  std::vector<std::optional<Track>> contact;
  std::array<std::optional<Track>, 6> body;  // x y z roll pitch yaw
};

}  // namespace

Timeline recorded_timeline(const model::Model& m, const record::SignalTable& signals) {
  auto rec = std::make_shared<Recorded>();
  int found = 0;
  for (const auto& leg : m.legs) {
    auto& legq = rec->q.emplace_back();
    for (const auto& j : leg.joints) {
      const auto* c = signals.find("leg." + leg.name + "." + j + ".q");
      if (c) {
        if (c->unit != "rad")
          throw InputError(SourceLoc{signals.source().string(), 0, 0}, c->name,
                           "joint angle signal " + c->name + " is in '" + c->unit + "', expected rad");
        ++found;
        legq.emplace_back(track(signals, *c));
      } else {
        legq.emplace_back(std::nullopt);
      }
    }
    const auto* c = signals.find("leg." + leg.name + ".contact");
    rec->contact.push_back(c ? std::optional<Track>(track(signals, *c)) : std::nullopt);
  }
  const char* body_names[] = {"body.x", "body.y", "body.z", "body.roll", "body.pitch", "body.yaw"};
  for (std::size_t i = 0; i < 6; ++i)
    if (const auto* c = signals.find(body_names[i])) rec->body[i] = track(signals, *c);
  if (found == 0)
    throw InputError(SourceLoc{signals.source().string(), 0, 0}, "",
                     "the run records no joint angles, so there is nothing to draw",
                     "a run that can be re-rendered records leg.<LEG>.<joint>.q in rad (e.g. leg.RF.cf.q)");
  Timeline tl;
  tl.start = signals.rows() ? signals.time().front() : 0.0;
  tl.end = signals.rows() ? signals.time().back() : 0.0;
  const model::Model* mp = &m;
  tl.pose = [rec, mp](double t) {
    RobotPose p = zero_pose(*mp);
    for (std::size_t l = 0; l < rec->q.size(); ++l) {
      for (std::size_t j = 0; j < rec->q[l].size(); ++j)
        if (rec->q[l][j]) p.q[l][j] = rec->q[l][j]->at(t);
      if (rec->contact[l]) p.contact[l] = rec->contact[l]->at(t) > 0.5 ? 1 : 0;
    }
    auto b = [&](std::size_t i) { return rec->body[i] ? rec->body[i]->at(t) : 0.0; };
    p.body = Eigen::Isometry3d::Identity();
    p.body.translation() = Eigen::Vector3d(b(0), b(1), b(2));
    p.body.linear() = (Eigen::AngleAxisd(b(5), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(b(4), Eigen::Vector3d::UnitY()) *
                       Eigen::AngleAxisd(b(3), Eigen::Vector3d::UnitX()))
                          .toRotationMatrix();
    p.rest_on_ground = !rec->body[2].has_value();
    return p;
  };
  return tl;
}

}  // namespace blaberus::render
