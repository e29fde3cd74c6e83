#include "tasks/joint_angle_export.h"

#include <fmt/format.h>

#include <numbers>

#include "common/atomic_file.h"

namespace blaberus::tasks {

std::optional<model::AngleConvention> convention_named(const std::string& name) {
  for (const auto& [value, n] : dsl::EnumNames<model::AngleConvention>::names)
    if (name == n) return value;
  return std::nullopt;
}

void write_joint_angles_csv(const std::filesystem::path& path, const model::Model& model, const analysis::WalkingTrace& tr,
                            model::AngleConvention to) {
  constexpr double kDeg = 180.0 / std::numbers::pi;
  // Per trace leg: the model leg and the trace's joint columns in the leg's order.
  struct LegColumns {
    const model::LegModel* leg;
    std::vector<std::size_t> joints;
  };
  std::vector<LegColumns> legs;
  for (std::size_t l = 0; l < tr.leg_names.size(); ++l) {
    LegColumns c{model.find_leg(tr.leg_names[l]), {}};
    for (std::size_t j = 0; j < tr.joint_leg.size(); ++j)
      if (tr.joint_leg[j] == static_cast<int>(l)) c.joints.push_back(j);
    if (c.leg && c.joints.size() == static_cast<std::size_t>(c.leg->dof())) legs.push_back(std::move(c));
  }
  AtomicOutput out(path);
  auto& o = out.stream();
  o << "t_s";
  for (const auto& c : legs)
    for (auto j : c.joints) o << ',' << tr.joint_names[j] << ".q_deg," << tr.joint_names[j] << ".q_des_deg";
  o << '\n';
  std::vector<double> q, qd;
  for (std::size_t k = 0; k < tr.t.size(); ++k) {
    o << fmt::format("{:.6f}", tr.t[k]);
    for (const auto& c : legs) {
      q.clear();
      qd.clear();
      for (auto j : c.joints) {
        q.push_back(tr.q[j][k]);
        qd.push_back(tr.q_des[j][k]);
      }
      const auto a = model::from_engine(*c.leg, q, to), d = model::from_engine(*c.leg, qd, to);
      for (std::size_t i = 0; i < a.size(); ++i) o << fmt::format(",{:.9g},{:.9g}", a[i] * kDeg, d[i] * kDeg);
    }
    o << '\n';
  }
  out.commit();
}

}  // namespace blaberus::tasks
