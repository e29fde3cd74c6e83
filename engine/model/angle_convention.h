#pragma once
// Joint-angle conventions at the edges of the engine. Inside, angles are always the engine
// convention (see model.h). The others:
//   appendix  - the seed's chapter 3 equations and appendix forward kinematics: gamma is the
//               joint's rotation from the designed (pre-inclined) coxa direction;
//               gamma_appendix = gamma + coxa_inclination on legs whose gamma_zero is lateral_axis.
//   yobotics  - the seed's simulation angles fed to forward_rf() & co: CF from the lateral axis
//               of the coxa II frame (cf_yob = cf + atan2(-l2.y, -l2.x)), FT from the femur's
//               extension (ft_yob = ft - 90 deg); gamma as appendix.
//   cockroach - the seed's equation 46 (cockroach and Robot III): gamma from the lateral axis,
//               CF from the coxa's extension (cf + 90 deg), FT from the femur's extension
//               (ft - 90 deg).
// All conversions act on right-side-equivalent angles, so the left legs' mirrored signs are kept.
#include <span>
#include <string>
#include <vector>

#include "dsl/archive.h"
#include "model/model.h"

namespace blaberus::model {

enum class AngleConvention { Engine, Appendix, Yobotics, Cockroach };

std::vector<double> to_engine(const LegModel& leg, std::span<const double> q, AngleConvention from);
std::vector<double> from_engine(const LegModel& leg, std::span<const double> q, AngleConvention to);

}  // namespace blaberus::model

template <>
struct blaberus::dsl::EnumNames<blaberus::model::AngleConvention> {
  using C = blaberus::model::AngleConvention;
  static constexpr std::array names{std::pair{C::Engine, "engine"}, std::pair{C::Appendix, "appendix"},
                                    std::pair{C::Yobotics, "yobotics"}, std::pair{C::Cockroach, "cockroach"}};
};
