#pragma once
// How much torque each joint's muscle pair can give at the supply pressure (the seed's 10.4
// question: are the actuators strong enough?): one line at the regulator pressure, the other
// vented, by eq. 44 with the run's force model, at a pose and at the weakest angle of the joint's
// ROM (the other joints held).
#include <vector>

#include "pneumatics/pneumatic_model.h"

namespace blaberus::pneumatics {

struct JointCapacity {
  double toward_positive = 0;  // [N m] the most torque toward larger engine angles at the pose (>= 0)
  double toward_negative = 0;  // [N m] the most toward smaller angles at the pose (<= 0)
  double weakest_positive = 0, weakest_negative = 0;  // the same, at the weakest angle of the ROM
};

// Per joint of `pm`, at joint angles q (model order); `rom_samples` angles across each ROM (at
// least 2), or 0 for the pose alone (the weakest values are then the pose's).
std::vector<JointCapacity> torque_capacity(const PneumaticModel& pm, const std::vector<double>& q, int rom_samples = 41);

// needed / capacity in the direction of `needed` (0 for no demand; +inf when the pair gives none
// that way).
double capacity_use(double needed, double toward_positive, double toward_negative);

}  // namespace blaberus::pneumatics
