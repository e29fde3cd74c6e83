#pragma once
// What the tensioning reflex costs each joint: its offline minimum pressures hold the
// antagonist's muscles in tension, so that muscle pulls against every move the other side makes.
// Per joint, over its range of motion (the other joints at mid range): the minimum pressure of
// each line, the torque the reflex-pressurised antagonist takes away (co-contraction), and the
// fraction of the joint's net torque capacity (one side at the supply, the other vented) kept.
#include <string>
#include <vector>

#include "pneumatics/pneumatic_model.h"

namespace blaberus::pneumatics {

struct ReflexBudget {
  std::string joint;                       // "RF.cf"
  double flexor_min_gauge[2] = {0, 0};     // [Pa] lowest and highest reflex pressure over the ROM
  double extensor_min_gauge[2] = {0, 0};
  double co_contraction_torque = 0;        // [N m] largest torque the reflex pressures take from a move
  double capacity_kept = 1;                // smallest fraction of net torque kept, both directions
};

std::vector<ReflexBudget> reflex_budget(const PneumaticModel& pm, int samples = 41);

}  // namespace blaberus::pneumatics
