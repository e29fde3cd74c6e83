#pragma once
// Typed quantities for scenario structs: a Length can only be read from a length ("4.452 in"),
// an Angle only from an angle ("35 deg"). Values are SI.
#include <numbers>

#include "dsl/units.h"

namespace blaberus::dsl {

template <Dim D>
struct Q {
  static constexpr Dim dim = D;
  double si = 0.0;
  constexpr bool operator==(const Q&) const = default;
};

using Length = Q<dims::Length>;
using Angle = Q<dims::Angle>;
using Mass = Q<dims::Mass>;
using Time = Q<dims::Time>;
using Frequency = Q<dims::Frequency>;
using Force = Q<dims::Force>;
using Pressure = Q<dims::Pressure>;
using InertiaQ = Q<dims::Inertia>;
using Velocity = Q<dims::Velocity>;
using AngularVelocity = Q<dims::AngularVelocity>;
using Torque = Q<dims::Torque>;
using Area = Q<dims::Area>;
using Volume = Q<dims::Volume>;
using Temperature = Q<dims::Temperature>;
using SonicConductance = Q<dims::SonicConductance>;
using Stiffness = Q<Dim{0, 1, -2, 0}>;  // N/m: a linear spring
using Damping = Q<Dim{0, 1, -1, 0}>;    // N*s/m: a linear damper

constexpr Length inches(double v) { return {v * 0.0254}; }
constexpr Angle degrees(double v) { return {v * std::numbers::pi / 180.0}; }
constexpr Time seconds(double v) { return {v}; }
constexpr Pressure psi(double v) { return {v * 4.4482216152605 / (0.0254 * 0.0254)}; }

}  // namespace blaberus::dsl
