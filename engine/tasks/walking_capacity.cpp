#include "tasks/walking_capacity.h"

#include <cmath>

#include "pneumatics/torque_capacity.h"
#include "sim/inverse_statics.h"

namespace blaberus::tasks {

nlohmann::json walking_capacity(const model::Model& model, const sim::RobotDynamics& rd, const pneumatics::PneumaticModel& pm,
                                const analysis::WalkingTrace& tr, double gravity) {
  const std::size_t nj = tr.q.size(), nl = tr.leg_names.size();
  if (nj != static_cast<std::size_t>(model.joint_count()) || nl != model.legs.size())
    return {{"reason", "the trace's joints or legs are not the model's"}};
  struct Peak {
    double use = 0, needed = 0, t = 0;
  };
  std::vector<Peak> peak(nj);
  int poses = 0;
  double next = tr.settle;
  std::vector<double> q(nj);
  std::vector<char> on_ground(nl);
  for (std::size_t k = 0; k < tr.t.size(); ++k) {
    if (tr.t[k] + 1e-9 < next) continue;
    next = tr.t[k] + kWalkingCapacityStep;
    bool any = false, finite = true;
    for (std::size_t l = 0; l < nl; ++l) {
      // Contact where the plant reports it, else the commanded stance.
      const auto& c = l < tr.foot_contact.size() && tr.foot_contact[l].size() == tr.t.size() ? tr.foot_contact[l] : tr.stance[l];
      on_ground[l] = c[k];
      any |= c[k] != 0;
    }
    for (std::size_t j = 0; j < nj; ++j) finite &= std::isfinite(q[j] = tr.q[j][k]);
    if (!any || !finite) continue;
    const auto load = sim::static_load(model, rd, q, on_ground, 1.0, gravity);
    const auto cap = pneumatics::torque_capacity(pm, q, 0);  // the pose only: the ROM sweep is the standing check's
    for (std::size_t j = 0; j < nj && j < cap.size(); ++j) {
      const double use = pneumatics::capacity_use(load.torque[j], cap[j].toward_positive, cap[j].toward_negative);
      if (use > peak[j].use) peak[j] = {use, load.torque[j], tr.t[k]};
    }
    ++poses;
  }
  if (poses == 0) return {{"reason", "no logged pose after settling has a foot on the ground"}};
  nlohmann::json joints = nlohmann::json::array();
  int short_count = 0;
  std::size_t worst = 0;
  for (std::size_t j = 0; j < nj; ++j) {
    short_count += peak[j].use > 1;
    if (peak[j].use > peak[worst].use) worst = j;
    joints.push_back({{"joint", tr.joint_names[j]},
                      {"peak_use", std::isfinite(peak[j].use) ? nlohmann::json(peak[j].use) : nlohmann::json(nullptr)},
                      {"peak_needed_Nm", peak[j].needed},
                      {"at_s", peak[j].t}});
  }
  return {{"what", "static torque of the measured pose with the weight on the feet in contact (inverse statics, body level), against one line at the supply pressure and the other vented (eq. 44), at poses every 0.05 s after settling"},
          {"poses", poses},
          {"joints", joints},
          {"short", short_count},
          {"worst_joint", tr.joint_names[worst]},
          {"worst_use", std::isfinite(peak[worst].use) ? nlohmann::json(peak[worst].use) : nlohmann::json(nullptr)}};
}

}  // namespace blaberus::tasks
