#include "gait/foot_path.h"

namespace blaberus::gait {

Eigen::Vector3d FootPath::swing_point(double x, double start) const {
  const double span = aep - start;
  if (!(span > 0)) return stance_point(x);
  const double s = (x - start) / span;  // 0 at lift-off, 1 at the AEP
  const double z = 4.0 * (zmax - ground) / (span * span) * (x - start) * (aep - x) + ground;  // equation 31
  const double outward = y < 0 ? -1.0 : 1.0;
  return {x, y + outward * bulge * 4.0 * s * (1.0 - s), z};
}

const dsl::FootPathConfig& path_config(const dsl::GaitConfig& cfg, const std::string& leg_type) {
  if (leg_type == "front") return cfg.front;
  if (leg_type == "middle") return cfg.middle;
  return cfg.rear;
}

FootPath foot_path(const dsl::GaitConfig& cfg, const model::LegModel& leg) {
  const auto& c = path_config(cfg, leg.type);
  FootPath p;
  p.aep = c.aep.si;
  p.pep = c.pep.si;
  p.ground = c.ground.si;
  p.zmax = c.zmax.si;
  p.y = leg.side == model::Side::Left ? -c.y.si : c.y.si;
  p.bulge = c.bulge.si;
  return p;
}

std::vector<Eigen::Vector3d> cycle_points(const FootPath& path, int per_phase) {
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i <= per_phase; ++i) out.push_back(path.stance_point(path.aep - path.stroke() * i / per_phase));
  const auto sw = swing_points(path, path.pep, per_phase);
  out.insert(out.end(), sw.begin() + 1, sw.end() - 1);
  return out;
}

std::vector<Eigen::Vector3d> swing_points(const FootPath& path, double start, int n) {
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i <= n; ++i) {
    const double x = start + (path.aep - start) * i / n;
    out.push_back(path.swing_point(x, start));
  }
  return out;
}

}  // namespace blaberus::gait
