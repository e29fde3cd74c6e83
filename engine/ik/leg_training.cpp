#include "ik/leg_training.h"

#include <fmt/format.h>

#include "common/errors.h"

namespace blaberus::ik {

int seed_hidden_size(const std::string& leg_type) { return leg_type == "front" ? 15 : leg_type == "middle" ? 12 : 9; }

LegTraining train_leg(const model::LegModel& leg, const LegTrainingSettings& s, const std::atomic<bool>* stop,
                      const std::function<void(std::size_t, std::size_t)>& grid_progress,
                      const std::function<void(int, int)>& train_progress) {
  LegTraining t;
  t.grid = solve_grid(leg, s.box, s.mmp, stop, grid_progress);
  if (stop && *stop) {
    t.stopped = true;
    return t;
  }
  // Training data: targets solved on target, joints at most rom_margin outside the ROM (the
  // seed's own paths leave it by about 3.5 deg at their ends).
  std::vector<const GridPoint*> kept;
  for (const auto& g : t.grid)
    if (g.result.on_target() && g.result.rom_excess <= s.rom_margin) kept.push_back(&g);
  if (kept.size() < 50)
    throw RunError(fmt::format("only {} of {} grid targets of the {} leg are reachable: too few to train on; move the box into the workspace",
                               kept.size(), t.grid.size(), leg.type));
  Eigen::MatrixXd x(static_cast<Eigen::Index>(kept.size()), 3), y(static_cast<Eigen::Index>(kept.size()), leg.dof());
  for (std::size_t i = 0; i < kept.size(); ++i) {
    x.row(static_cast<Eigen::Index>(i)) = kept[i]->target.transpose();
    y.row(static_cast<Eigen::Index>(i)) = kept[i]->result.q.transpose();
  }
  t.kept = kept.size();
  t.trained = train_network(x, y, s.training, stop, train_progress);
  t.stopped = stop && *stop;
  return t;
}

NetworkWeights weights_of(const model::LegModel& leg, const std::string& rom_set, const LegTrainingSettings& s, const LegTraining& t) {
  const double deg = 180.0 / M_PI, in = 0.0254;
  NetworkWeights w;
  w.leg_type = leg.type;
  w.joints = leg.joints;
  w.rom_set = rom_set;
  w.network = t.trained.network;
  std::vector<double> val_max;
  for (Eigen::Index i = 0; i < t.trained.validation_max_abs.size(); ++i) val_max.push_back(t.trained.validation_max_abs(i) * deg);
  w.training = {{"leg", leg.name},
                {"grid", {{"x_in", {s.box.min.x() / in, s.box.max.x() / in}},
                          {"y_in", {s.box.min.y() / in, s.box.max.y() / in}},
                          {"z_in", {s.box.min.z() / in, s.box.max.z() / in}},
                          {"spacing_in", s.box.spacing / in},
                          {"targets", t.grid.size()}}},
                {"samples", {{"train", t.trained.train_samples}, {"validation", t.trained.validation_samples}}},
                {"rom_margin_deg", s.rom_margin * deg},
                {"seed", s.training.seed},
                {"hidden", s.training.hidden},
                {"iterations", t.trained.iterations},
                {"train_rmse_deg", t.trained.train_rmse * deg},
                {"validation_rmse_deg", t.trained.validation_rmse * deg},
                {"validation_max_abs_deg", val_max},
                {"optimiser", "Levenberg-Marquardt (Eigen unsupported/LevenbergMarquardt), early stop on the validation set"}};
  return w;
}

}  // namespace blaberus::ik
