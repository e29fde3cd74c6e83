#pragma once
// What every gait generator gives the leg controllers each control tick: per leg whether it is
// in stance and its foot target in the leg's BC frame. Transitions are logged as events for the
// footfall diagram and the metrics. Legs are in the model's canonical order (RF RM RR LF LM LR).
#include <Eigen/Core>
#include <span>
#include <vector>

#include "gait/foot_path.h"

namespace blaberus::gait {

struct LegCommand {
  bool stance = true;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  // [m]
};

struct GaitEvent {
  double t = 0;       // [s]
  int leg = 0;
  bool liftoff = false;  // stance -> swing; otherwise touchdown (swing -> stance)
  double x = 0;       // foot target x at the transition [m]
};

class Gait {
 public:
  explicit Gait(std::vector<FootPath> paths) : paths_(std::move(paths)), legs_(paths_.size()) {}
  virtual ~Gait() = default;
  int leg_count() const { return static_cast<int>(paths_.size()); }
  const FootPath& path(int leg) const { return paths_.at(static_cast<std::size_t>(leg)); }

  // Advances to time t (the previous call's t + dt). `measured_x` is each foot's x from forward
  // kinematics of the measured joint angles (generators that ignore the plant may not use it).
  void step(double t, double dt, std::span<const double> measured_x);
  const std::vector<LegCommand>& legs() const { return legs_; }
  const std::vector<GaitEvent>& events() const { return events_; }

 protected:
  virtual void do_step(double t, double dt, std::span<const double> measured_x) = 0;
  std::vector<FootPath> paths_;
  std::vector<LegCommand> legs_;

 private:
  std::vector<GaitEvent> events_;
  std::vector<bool> previous_;
};

// Index helpers of the canonical six-leg order: side 0 (right) or 1 (left), type 0..2 (front..rear).
inline int leg_at(int side, int type) { return 3 * side + type; }
inline int contralateral(int leg) { return (leg + 3) % 6; }

}  // namespace blaberus::gait
