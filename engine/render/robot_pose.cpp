#include "render/robot_pose.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "common/errors.h"
#include "common/text.h"
#include "dsl/tree.h"
#include "record/signal_scheme.h"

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

RobotPose from_model_pose(const model::Model& m, const model::Pose& pose) {
  RobotPose p = zero_pose(m);
  p.q = pose.q;
  if (pose.body_height) {
    p.rest_on_ground = false;
    p.body.translation() = Eigen::Vector3d(0, 0, *pose.body_height);
  }
  return p;
}

RobotPose load_pose(const model::Model& m, const std::filesystem::path& file) { return from_model_pose(m, model::load_pose(m, file)); }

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
      const auto* c = signals.find(record::joint_signal(leg.name + "." + j, "q"));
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
    const auto* c = signals.find(record::leg_signal(leg.name, "contact"));
    rec->contact.push_back(c ? std::optional<Track>(track(signals, *c)) : std::nullopt);
  }
  for (std::size_t i = 0; i < 6; ++i)
    if (const auto* c = signals.find(record::kBodySignals[i])) rec->body[i] = track(signals, *c);
  if (found == 0)
    throw InputError(SourceLoc{signals.source().string(), 0, 0}, "",
                     "the run records no joint angles, so there is nothing to draw",
                     "a run that can be re-rendered records joint.<LEG>.<joint>.q in rad (e.g. joint.RF.cf.q)");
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
