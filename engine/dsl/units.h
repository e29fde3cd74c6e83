#pragma once
// Physical quantities of the scenario language. Values are SI inside the engine; units appear
// only at this edge. Angle is kept as its own dimension (radian) so that "35" where an angle
// is required, or "4 in" where an angle is required, are both errors rather than silent guesses.
#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace blaberus::dsl {

// Exponents of length, mass, time, angle and temperature.
struct Dim {
  int length = 0, mass = 0, time = 0, angle = 0, temperature = 0;
  constexpr bool operator==(const Dim&) const = default;
  constexpr Dim operator*(const Dim& o) const {
    return {length + o.length, mass + o.mass, time + o.time, angle + o.angle, temperature + o.temperature};
  }
  constexpr Dim operator/(const Dim& o) const {
    return {length - o.length, mass - o.mass, time - o.time, angle - o.angle, temperature - o.temperature};
  }
  constexpr Dim pow(int n) const { return {length * n, mass * n, time * n, angle * n, temperature * n}; }
};

namespace dims {
inline constexpr Dim None{};
inline constexpr Dim Length{1, 0, 0, 0};
inline constexpr Dim Mass{0, 1, 0, 0};
inline constexpr Dim Time{0, 0, 1, 0};
inline constexpr Dim Angle{0, 0, 0, 1};
inline constexpr Dim Frequency{0, 0, -1, 0};
inline constexpr Dim Velocity{1, 0, -1, 0};
inline constexpr Dim AngularVelocity{0, 0, -1, 1};
inline constexpr Dim Force{1, 1, -2, 0};
inline constexpr Dim Torque{2, 1, -2, 0};
inline constexpr Dim Pressure{-1, 1, -2, 0};
inline constexpr Dim Inertia{2, 1, 0, 0};
inline constexpr Dim Area{2, 0, 0, 0};
inline constexpr Dim Volume{3, 0, 0, 0};
inline constexpr Dim Temperature{0, 0, 0, 0, 1};
// ISO 6358 sonic conductance: volume flow per unit upstream pressure, m^3/(s*Pa).
inline constexpr Dim SonicConductance{4, -1, 1, 0};
}  // namespace dims

// Human name of a dimension ("length", "angle", "mass*length^2", ...).
std::string dim_name(const Dim& d);
// The name with its article, for sentences ("a length", "an angle", "a quantity in kg*m^2").
std::string a_dim_name(const Dim& d);
// The SI symbol the engine prints a dimension in ("m", "rad", "kg*m^2", ...).
std::string si_symbol(const Dim& d);
// Units accepted for a dimension, for messages and the JSON Schema ("in, mm, m, ...").
std::string units_for(const Dim& d);

struct Quantity {
  double si = 0.0;  // value in SI (radians for angles)
  Dim dim;
};

// A unit expression such as "in", "lb*in^2", "m/s", "kPa". Returns nullopt if unknown.
struct UnitDef {
  double scale;  // SI value of one of this unit
  Dim dim;
};
std::optional<UnitDef> parse_unit(std::string_view unit);

// "4.452 in", "-35deg", "6.2e-1 lb*in^2", "0.5" (dimensionless). Throws std::invalid_argument
// with a message that says what is wrong.
Quantity parse_quantity(std::string_view text);

// A quantity printed in SI with enough digits to read back exactly ("0.1130808 m").
std::string format_si(const Quantity& q);

}  // namespace blaberus::dsl
