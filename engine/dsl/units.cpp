#include "dsl/units.h"

#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace blaberus::dsl {
namespace {

struct NamedUnit {
  const char* name;
  double scale;
  Dim dim;
};

constexpr double kInch = 0.0254;
constexpr double kPound = 0.45359237;        // pound-mass (avoirdupois), exact
constexpr double kPoundForce = 4.4482216152605;  // lbf = lb * standard gravity, exact
constexpr double kStandardGravity = 9.80665;

// "lb" is pound-mass and "lbf" pound-force: the seed writes both as "pound", so the scenario
// language makes the difference explicit.
const std::vector<NamedUnit>& unit_table() {
  static const std::vector<NamedUnit> t = {
      {"m", 1.0, dims::Length},         {"cm", 1e-2, dims::Length},
      {"mm", 1e-3, dims::Length},       {"in", kInch, dims::Length},
      {"ft", 12 * kInch, dims::Length}, {"kg", 1.0, dims::Mass},
      {"g", 1e-3, dims::Mass},          {"lb", kPound, dims::Mass},
      {"s", 1.0, dims::Time},           {"ms", 1e-3, dims::Time},
      {"us", 1e-6, dims::Time},         {"min", 60.0, dims::Time},
      {"rad", 1.0, dims::Angle},        {"deg", std::numbers::pi / 180.0, dims::Angle},
      {"Hz", 1.0, dims::Frequency},     {"kHz", 1e3, dims::Frequency},
      {"N", 1.0, dims::Force},          {"kN", 1e3, dims::Force},
      {"lbf", kPoundForce, dims::Force}, {"Pa", 1.0, dims::Pressure},
      {"kPa", 1e3, dims::Pressure},     {"MPa", 1e6, dims::Pressure},
      {"bar", 1e5, dims::Pressure},     {"psi", kPoundForce / (kInch * kInch), dims::Pressure},
      {"atm", 101325.0, dims::Pressure}, {"L", 1e-3, dims::Volume},
      {"J", 1.0, dims::Torque},          {"g0", kStandardGravity, {1, 0, -2, 0}},
      {"K", 1.0, dims::Temperature},
  };
  return t;
}

std::optional<UnitDef> parse_unit_factor(std::string_view f) {
  int power = 1;
  if (auto caret = f.find('^'); caret != std::string_view::npos) {
    const auto exp = f.substr(caret + 1);
    auto [p, ec] = std::from_chars(exp.data(), exp.data() + exp.size(), power);
    if (ec != std::errc{} || p != exp.data() + exp.size() || power < -12 || power > 12) return std::nullopt;  // bounded: Dim exponents are int
    f = f.substr(0, caret);
  }
  for (const auto& u : unit_table()) {
    if (f == u.name) return UnitDef{std::pow(u.scale, power), u.dim.pow(power)};
  }
  return std::nullopt;
}

}  // namespace

std::optional<UnitDef> parse_unit(std::string_view unit) {
  if (unit.empty()) return std::nullopt;
  UnitDef acc{1.0, dims::None};
  bool divide = false;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= unit.size(); ++i) {
    if (i == unit.size() || unit[i] == '*' || unit[i] == '/') {
      auto f = parse_unit_factor(unit.substr(start, i - start));
      if (!f) return std::nullopt;
      if (divide) {
        acc.scale /= f->scale;
        acc.dim = acc.dim / f->dim;
      } else {
        acc.scale *= f->scale;
        acc.dim = acc.dim * f->dim;
      }
      if (i < unit.size()) divide = unit[i] == '/';
      start = i + 1;
    }
  }
  return acc;
}

std::string dim_name(const Dim& d) {
  if (d == dims::None) return "dimensionless number";
  if (d == dims::Length) return "length";
  if (d == dims::Mass) return "mass";
  if (d == dims::Time) return "time";
  if (d == dims::Angle) return "angle";
  if (d == dims::Frequency) return "frequency";
  if (d == dims::Force) return "force";
  if (d == dims::Torque) return "torque";
  if (d == dims::Pressure) return "pressure";
  if (d == dims::Inertia) return "moment of inertia";
  if (d == dims::Velocity) return "velocity";
  if (d == dims::AngularVelocity) return "angular velocity";
  if (d == dims::Volume) return "volume";
  if (d == dims::Temperature) return "temperature";
  if (d == dims::SonicConductance) return "sonic conductance";
  if (d == Dim{0, 1, -2, 0}) return "force per length";  // a spring stiffness
  return si_symbol(d);
}

std::string a_dim_name(const Dim& d) {
  const std::string name = dim_name(d);
  if (name == si_symbol(d)) return "a quantity in " + name;
  return (std::string("aeiou").find(name.front()) != std::string::npos ? "an " : "a ") + name;
}

std::string si_symbol(const Dim& d) {
  if (d == dims::None) return "";
  if (d == dims::Frequency) return "Hz";
  if (d == dims::Force) return "N";
  if (d == dims::Pressure) return "Pa";
  if (d == dims::Torque) return "N*m";
  std::string num, den;
  auto term = [](std::string& s, const char* sym, int e) {
    if (!s.empty()) s += "*";
    s += sym;
    if (e != 1) s += "^" + std::to_string(e);
  };
  const std::pair<const char*, int> parts[] = {{"kg", d.mass}, {"m", d.length}, {"s", d.time}, {"rad", d.angle}, {"K", d.temperature}};
  for (auto [sym, e] : parts)
    if (e > 0) term(num, sym, e);
  // The printed symbol must parse back: a denominator is one '/' per factor ("s^2/kg/m^2"), and
  // with nothing above the line the exponents are written negative ("rad^-1").
  for (auto [sym, e] : parts) {
    if (e >= 0) continue;
    if (num.empty()) {
      den += (den.empty() ? "" : "*") + std::string(sym) + "^" + std::to_string(e);
    } else {
      den += "/" + std::string(sym);
      if (e != -1) den += "^" + std::to_string(-e);
    }
  }
  return num.empty() ? den : num + den;
}

std::string units_for(const Dim& d) {
  std::string s;
  for (const auto& u : unit_table()) {
    if (u.dim == d) s += (s.empty() ? "" : ", ") + std::string(u.name);
  }
  if (d == dims::Inertia) s = "kg*m^2, lb*in^2, g*mm^2";
  if (d == dims::Velocity) s = "m/s, in/s, mm/s";
  if (d == dims::AngularVelocity) s = "rad/s, deg/s";
  if (d == dims::SonicConductance) s = "L/s/bar, m^3/s/Pa, m^4*s/kg";
  if (d == dims::Area) s = "m^2, cm^2, mm^2, in^2, ft^2";
  if (d == dims::Volume) s = "m^3, cm^3, mm^3, L, in^3";
  if (d == dims::Torque) s = "N*m, J, lbf*in, lbf*ft";
  if (d == Dim{0, 0, 0, -1}) s = "rad^-1, deg^-1";
  if (d == Dim{0, 0, 1, -1}) s = "s/rad, s/deg";
  if (d == Dim{-2, -1, 2, 0}) s = "N^-1*m^-1, s^2/kg/m^2";
  if (d == Dim{0, 1, -1, 0}) s = "kg/s, N*s/m, lbf*s/in";
  if (d == Dim{0, 1, -2, 0}) s = "N/m, kN/m, lbf/in, kg/s^2";
  if (d == Dim{1, 0, -2, 0}) s = "m/s^2, in/s^2, mm/s^2";
  if (d == Dim{1, 1, -1, 0}) s = "N*s, kg*m/s, lbf*s";
  if (d == Dim{2, 1, -1, -1}) s = "kg*m^2/s/rad, N*m*s/rad";
  if (s.empty()) s = si_symbol(d);
  return s;
}

Quantity parse_quantity(std::string_view text) {
  std::size_t b = text.find_first_not_of(" \t");
  if (b == std::string_view::npos) throw std::invalid_argument("empty value");
  text = text.substr(b);
  double v = 0;
  auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec == std::errc::result_out_of_range)
    throw std::invalid_argument("number '" + std::string(text) + "' is out of range");
  if (ec != std::errc{}) throw std::invalid_argument("'" + std::string(text) + "' is not a number");
  if (!std::isfinite(v)) throw std::invalid_argument("'" + std::string(text) + "' is not a finite number");
  std::string_view rest(p, static_cast<std::size_t>(text.data() + text.size() - p));
  const auto rb = rest.find_first_not_of(" \t");
  if (rb == std::string_view::npos) return {v, dims::None};
  rest = rest.substr(rb, rest.find_last_not_of(" \t") - rb + 1);
  if (rest == "%") return {v / 100.0, dims::None};
  auto u = parse_unit(rest);
  if (!u) throw std::invalid_argument("unknown unit '" + std::string(rest) + "'");
  const double si = v * u->scale;
  if (!std::isfinite(si)) throw std::invalid_argument("'" + std::string(text) + "' overflows in SI units");
  return {si, u->dim};
}

std::string format_si(const Quantity& q) {
  const std::string sym = si_symbol(q.dim);
  return sym.empty() ? fmt::format("{}", q.si) : fmt::format("{} {}", q.si, sym);
}

}  // namespace blaberus::dsl
