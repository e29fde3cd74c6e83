#include "analysis/walking_trace.h"

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "common/errors.h"
#include "record/signal_scheme.h"

namespace blaberus::analysis {
namespace {

// Moves a column out of the sink, checking it has one value per logged row.
std::vector<double> column(record::MemorySink& memory, const std::string& name, std::size_t samples) {
  if (!memory.find(name)) throw RunError(fmt::format("the run did not record signal '{}', which the walking metrics read", name));
  auto v = memory.take(name);
  if (v.size() != samples) throw RunError(fmt::format("signal '{}' has {} samples where the run logged {}", name, v.size(), samples));
  return v;
}

}  // namespace

Eigen::Matrix3d body_rotation(const Eigen::Vector3d& r) {
  return (Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

WalkingTrace walking_trace_from_signals(record::MemorySink& memory, const seam::PlantLayout& layout, bool with_contact) {
  WalkingTrace tr;
  const std::size_t nj = static_cast<std::size_t>(layout.joint_count()), nl = static_cast<std::size_t>(layout.leg_count());
  for (const auto& leg : layout.legs) tr.leg_names.push_back(leg.name);
  for (const auto& j : layout.joints) {
    tr.joint_names.push_back(j.name);
    tr.joint_leg.push_back(j.leg_index);
  }
  const auto* first = nj > 0 ? memory.find(record::joint_signal(layout.joint_name(0), "q")) : nullptr;
  if (!first) throw RunError("the run recorded no joint angles, which the walking metrics read");
  tr.t = *first->t;
  const std::size_t n = tr.t.size();
  tr.q.resize(nj);
  tr.q_des.resize(nj);
  for (std::size_t j = 0; j < nj; ++j) {
    tr.q[j] = column(memory, record::joint_signal(layout.joints[j].name, "q"), n);
    tr.q_des[j] = column(memory, record::joint_signal(layout.joints[j].name, "q_des"), n);
  }
  tr.foot_des.assign(nl, std::vector<Eigen::Vector3d>(n));
  tr.foot.assign(nl, std::vector<Eigen::Vector3d>(n));
  tr.stance.assign(nl, std::vector<char>(n));
  if (with_contact) tr.foot_contact.assign(nl, std::vector<char>(n));
  for (std::size_t l = 0; l < nl; ++l) {
    const std::string& leg = layout.legs[l].name;
    for (int i = 0; i < 3; ++i) {
      const std::string axis(1, "xyz"[i]);
      const auto target = column(memory, record::leg_signal(leg, "target." + axis), n);
      const auto foot = column(memory, record::leg_signal(leg, "foot." + axis), n);
      for (std::size_t k = 0; k < n; ++k) {
        tr.foot_des[l][k](i) = target[k];
        tr.foot[l][k](i) = foot[k];
      }
    }
    const auto stance = column(memory, record::leg_signal(leg, "stance"), n);
    for (std::size_t k = 0; k < n; ++k) tr.stance[l][k] = stance[k] > 0.5 ? 1 : 0;
    if (with_contact) {
      const auto contact = column(memory, record::leg_signal(leg, "contact"), n);
      for (std::size_t k = 0; k < n; ++k) tr.foot_contact[l][k] = contact[k] > 0.5 ? 1 : 0;
      if (memory.find(record::leg_signal(leg, "load"))) {
        tr.foot_load.resize(nl);
        tr.foot_load[l] = column(memory, record::leg_signal(leg, "load"), n);
      }
    }
  }
  // The body: recorded, or held at the origin by a plant that has no world.
  tr.body_pos.assign(n, Eigen::Vector3d::Zero());
  tr.body_rpy.assign(n, Eigen::Vector3d::Zero());
  if (memory.find(record::kStanceSpeedSignal)) tr.stance_speed = column(memory, record::kStanceSpeedSignal, n);
  if (memory.find(record::kBodySignals[0])) {
    for (int i = 0; i < 3; ++i) {
      const auto p = column(memory, record::kBodySignals[static_cast<std::size_t>(i)], n);
      const auto r = column(memory, record::kBodySignals[static_cast<std::size_t>(i + 3)], n);
      for (std::size_t k = 0; k < n; ++k) {
        tr.body_pos[k](i) = p[k];
        tr.body_rpy[k](i) = r[k];
      }
    }
  }
  return tr;
}

}  // namespace blaberus::analysis
