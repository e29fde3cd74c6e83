#include "analysis/clearance.h"

#include "kinematics/forward.h"

namespace blaberus::analysis {

std::vector<std::vector<std::array<double, 3>>> clearance_heights(const model::Model& model, const WalkingTrace& tr,
                                                                  const std::function<double(double, double)>& ground_height) {
  const std::size_t n = tr.t.size();
  std::vector<Eigen::Matrix3d> rot(n);  // once per sample, shared by the six legs
  for (std::size_t k = 0; k < n; ++k) rot[k] = body_rotation(tr.body_rpy[k]);
  std::vector<std::vector<std::array<double, 3>>> out(tr.leg_names.size());
  for (std::size_t l = 0; l < tr.leg_names.size(); ++l) {
    const auto* leg = model.find_leg(tr.leg_names[l]);
    if (!leg) continue;
    std::vector<std::size_t> joints;
    for (std::size_t j = 0; j < tr.joint_leg.size(); ++j)
      if (tr.joint_leg[j] == static_cast<int>(l)) joints.push_back(j);
    if (joints.size() != static_cast<std::size_t>(leg->dof())) continue;
    out[l].resize(n);
    std::vector<double> q(joints.size());
    for (std::size_t k = 0; k < n; ++k) {
      for (std::size_t i = 0; i < joints.size(); ++i) q[i] = tr.q[joints[i]][k];
      const auto pose = kinematics::forward_kinematics(*leg, q);
      for (std::size_t p = 0; p < kClearancePoints.size(); ++p) {
        const Eigen::Vector3d w = tr.body_pos[k] + rot[k] * pose.body_frame[p + 1];  // LegPose: bc, coxa_I_end, cf, ft, foot
        out[l][k][p] = w.z() - ground_height(w.x(), w.y());
      }
    }
  }
  return out;
}

}  // namespace blaberus::analysis
