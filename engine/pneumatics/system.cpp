#include "pneumatics/system.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace blaberus::pneumatics {
namespace {
constexpr double kR = kGasConstantAir;
}

namespace {

// The last lever angle's sine and cosine: a joint's flexor and extensor lines come one after the
// other and turn their levers through the same angle, so the second reuses the first's.
struct LeverTrig {
  double a = std::numeric_limits<double>::quiet_NaN(), sin = 0, cos = 1;
  void at(double angle) {
    if (angle == a) return;
    a = angle;
    sin = std::sin(angle);
    cos = std::cos(angle);
  }
};

// The line's volume at q; records each muscle's contraction and each span's lever in s.
double line_geometry(const PneumaticModel& pm, const PressureLine& line, const double* q, double* h_out, double* lever_out,
                     std::size_t& mi, std::size_t& si, LeverTrig& trig) {
  double v = line.dead_volume;
  for (const auto& m : line.muscles) {
    double h = m.h_ref;
    for (const auto& sp : m.spans) {
      trig.at(sp.mirror * q[sp.joint] - sp.reference);
      h += sp.shortening * sp.moment_arm * trig.sin / m.l0;
      lever_out[si++] = sp.efficiency * sp.mirror * sp.shortening * sp.moment_arm * trig.cos;
    }
    h_out[mi++] = h;
    const auto type = static_cast<std::size_t>(m.type);
    v += muscle_volume(pm.types[type], pm.volume_curves[type], m.l0, h);
  }
  return v;
}

// Torques from the recorded geometry and the current pressures.
void torques_from_state(const PneumaticModel& pm, const PneumaticState& s, double* tau, std::size_t n) {
  std::fill(tau, tau + n, 0.0);
  std::size_t mi = 0, si = 0;
  for (std::size_t i = 0; i < pm.lines.size(); ++i) {
    const double pg = s.lines[i].pressure - pm.atmosphere;
    for (const auto& m : pm.lines[i].muscles) {
      const double f = muscle_force(pm.types[static_cast<std::size_t>(m.type)], pm.force_model, pg, s.contraction[mi++]);
      for (const auto& sp : m.spans) tau[sp.joint] += s.lever[si++] * f;
    }
  }
}

}  // namespace

double line_volume(const PneumaticModel& pm, const PressureLine& line, const double* q) {
  double v = line.dead_volume;
  for (const auto& m : line.muscles) {
    const auto type = static_cast<std::size_t>(m.type);
    v += muscle_volume(pm.types[type], pm.volume_curves[type], m.l0, muscle_contraction(m, q));
  }
  return v;
}

void update_chamber(Chamber& c, double v_new, double dm, double t_in, double n) {
  if (v_new != c.v) c.p *= std::pow(c.v / v_new, n);
  c.v = v_new;
  if (dm > 0.0) {
    c.p += n * kR * t_in * dm / c.v;
  } else if (dm < 0.0 && c.m > 0.0) {
    dm = std::max(dm, -0.999 * c.m);
    c.p += n * c.p * dm / c.m;  // air leaves at the chamber's own temperature
  }
  c.m += dm;
  c.p = std::max(c.p, 1.0);
}

ChamberFlow step_chamber(Chamber& c, double v_new, const std::array<double, 2>& open, double supply, const ChamberGas& gas, double dt) {
  const double n = gas.polytropic_exponent, T = gas.temperature;
  // Pressure after the volume change alone (closed chamber: p V^n constant).
  const double p_vol = v_new == c.v ? c.p : c.p * std::pow(c.v / v_new, n);
  // The air flows from the state after that change: its temperature, like its pressure (the
  // temperature before it paired p_vol with the old density and misjudged the outflow).
  const double tc = c.m > 0.0 ? p_vol * v_new / (c.m * kR) : T;
  ChamberFlow f;
  if (open[0] > 0.0) {
    f.in = open[0] * mass_flow(gas.flow, supply, T, p_vol, tc) * dt;
    // An explicit step must not carry the chamber past the supply pressure (or back).
    const double eq = (supply - p_vol) * v_new / (n * kR * T);
    f.in = eq >= 0.0 ? std::min(f.in, eq) : std::max(f.in, eq);
  }
  if (open[1] > 0.0) {
    f.out = open[1] * mass_flow(gas.flow, p_vol, tc, gas.atmosphere, T) * dt;
    const double eq = (p_vol - gas.atmosphere) * c.m / (n * p_vol);
    f.out = eq >= 0.0 ? std::min(f.out, eq) : std::max(f.out, eq);
  }
  c.p = p_vol;
  c.v = v_new;
  update_chamber(c, v_new, f.in - f.out, T, n);
  return f;
}

PneumaticState initial_state(const PneumaticModel& pm, std::span<const double> q, std::span<const double> gauge_pressures) {
  PneumaticState s;
  s.lines.resize(pm.lines.size());
  std::size_t spans = 0;
  for (const auto& l : pm.lines)
    for (const auto& m : l.muscles) spans += m.spans.size();
  s.contraction.resize(static_cast<std::size_t>(pm.muscle_count()));
  s.lever.resize(spans);
  std::size_t mi = 0, si = 0;
  LeverTrig trig;
  for (std::size_t i = 0; i < pm.lines.size(); ++i) {
    auto& l = s.lines[i];
    l.volume = line_geometry(pm, pm.lines[i], q.data(), s.contraction.data(), s.lever.data(), mi, si, trig);
    l.pressure = pm.atmosphere + (gauge_pressures.empty() ? 0.0 : gauge_pressures[i]);
    l.mass = l.pressure * l.volume / (kR * pm.temperature);
  }
  s.supply_pressure = pm.supply.regulator_absolute;
  return s;
}

void set_duties(const PneumaticModel& pm, PneumaticState& s, std::span<const double> duties) {
  if (duties.size() != static_cast<std::size_t>(pm.valve_count()))
    throw std::invalid_argument("set_duties: " + std::to_string(duties.size()) + " duties for " + std::to_string(pm.valve_count()) + " valves");
  for (std::size_t i = 0; i < s.lines.size(); ++i) {
    auto& l = s.lines[i];
    const double in = std::clamp(duties[2 * i], 0.0, 1.0), out = std::clamp(duties[2 * i + 1], 0.0, 1.0);
    if (in > 0.0 && out > 0.0) {
      ++s.interlock_conflicts;
      if (s.interlock_log.size() < kInterlockLogSize) s.interlock_log.push_back({s.t, static_cast<int>(i)});
      l.duty[0] = l.duty[1] = 0.0;
    } else {
      l.duty[0] = in;
      l.duty[1] = out;
    }
  }
}

double line_gauge_pressure(const PneumaticModel& pm, const PneumaticState& s, int line) {
  return s.lines[static_cast<std::size_t>(line)].pressure - pm.atmosphere;
}

namespace {

// Switching model: each valve follows its PWM command, gated so that a valve may only start to
// open once its partner is fully closed and not commanded (the partner's closing delay included).
void update_switching_valves(const PneumaticModel& pm, PneumaticState& s, LineState& l) {
  for (int k = 0; k < 2; ++k) {
    auto& v = l.valve[k];
    const auto& other = l.valve[1 - k];
    bool cmd = pwm_command(l.duty[k], pm.timing.period, s.t);
    if (cmd && !v.accepted && (other.accepted || other.open)) {
      if (!v.held) ++s.interlock_deferrals;
      v.held = true;
      cmd = false;
    } else {
      v.held = false;
    }
    update_valve(v, cmd, s.t, pm.timing);
  }
}

}  // namespace

void step(const PneumaticModel& pm, const PneumaticOptions& opt, PneumaticState& s, std::span<const double> q, double dt) {
  const double n = pm.polytropic_exponent, T = pm.temperature;
  const bool finite = pm.supply.kind == dsl::SupplyKind::Finite;
  const double ps = finite ? s.supply_pressure : pm.supply.regulator_absolute;
  double drawn = 0.0;
  std::size_t mi = 0, si = 0;
  LeverTrig trig;
  for (std::size_t i = 0; i < s.lines.size(); ++i) {
    auto& l = s.lines[i];
    double open_in = 0.0, open_out = 0.0;
    if (opt.valve_model == dsl::ValveModelKind::Switching) {
      update_switching_valves(pm, s, l);
      open_in = l.valve[0].open ? 1.0 : 0.0;
      open_out = l.valve[1].open ? 1.0 : 0.0;
    } else {
      open_in = effective_duty(l.duty[0], pm.timing);
      open_out = effective_duty(l.duty[1], pm.timing);
    }
    const double v_new = line_geometry(pm, pm.lines[i], q.data(), s.contraction.data(), s.lever.data(), mi, si, trig);
    Chamber c{l.pressure, l.mass, l.volume};
    const ChamberFlow f = step_chamber(c, v_new, {open_in, open_out}, ps, {pm.flow, T, pm.atmosphere, n}, dt);
    l.pressure = c.p;
    l.mass = c.m;
    l.volume = c.v;
    l.flow[0] = f.in / dt;
    l.flow[1] = f.out / dt;
    drawn += f.in;
  }
  if (finite) {
    // The manifold (isothermal): the regulator refills it through its conductance.
    const double dm_reg = iso6358_mass_flow(pm.supply.conductance, 0.3, pm.supply.regulator_absolute, s.supply_pressure, T) * dt;
    const double eq = (pm.supply.regulator_absolute - s.supply_pressure) * pm.supply.line_volume / (kR * T);
    const double reg = std::min(dm_reg, std::max(0.0, eq + drawn));
    s.supply_pressure += kR * T * (reg - drawn) / pm.supply.line_volume;
    s.supply_pressure = std::clamp(s.supply_pressure, pm.atmosphere, pm.supply.regulator_absolute);
    s.supply_flow = reg / dt;
    s.supply_mass += reg;
  } else {
    s.supply_flow = drawn / dt;
    s.supply_mass += drawn;
  }
  s.t += dt;
}

void joint_torques(const PneumaticModel& pm, const PneumaticState& s, std::span<const double> q, std::span<double> tau) {
  std::fill(tau.begin(), tau.end(), 0.0);
  for (std::size_t i = 0; i < pm.lines.size(); ++i) {
    const double pg = s.lines[i].pressure - pm.atmosphere;
    for (const auto& m : pm.lines[i].muscles) {
      const auto& t = pm.types[static_cast<std::size_t>(m.type)];
      const double f = muscle_force(t, pm.force_model, pg, muscle_contraction(m, q.data()));
      add_muscle_torque(m, f, q.data(), tau.data());
    }
  }
}

void advance(const PneumaticModel& pm, const PneumaticOptions& opt, PneumaticState& s, std::span<const double> q,
             std::span<const double> qdot, double dt, std::span<double> tau) {
  const int n = std::max(1, static_cast<int>(std::ceil(dt / opt.substep - 1e-9)));
  const double h = dt / n;
  // The step's torque is the one at its start: the pressures the chambers hold, on the levers
  // where the last step's end put the joints. Bullet's step is symplectic Euler (velocity, then
  // position), which with the force taken at the step's start is the leapfrog scheme, second order
  // in the positions; the last step's end geometry is off the joints by dt^2 times their
  // acceleration, which keeps that order. A torque averaged over the step, or taken at its end,
  // reads the pressures ahead of the motion, and that lead is first order in the step: the
  // trapezoid mean used before left air walking's tracking errors 2.8-3.9 % low at 1 ms against
  // 0.25 ms (README, convergence study). Where the pressures were set since (a reset, a
  // precharge), the levers are taken where the joints are.
  bool cached = s.end_tau.size() == tau.size() && s.end_pressure.size() == s.lines.size();
  for (std::size_t i = 0; cached && i < s.lines.size(); ++i) cached = s.end_pressure[i] == s.lines[i].pressure;
  if (cached) {
    std::copy(s.end_tau.begin(), s.end_tau.end(), tau.begin());
  } else {
    joint_torques(pm, s, q, tau);
  }
  auto& qi = s.scratch_q;
  qi.resize(q.size());
  for (int i = 1; i <= n; ++i) {
    for (std::size_t j = 0; j < qi.size(); ++j) qi[j] = q[j] + qdot[j] * h * i;
    step(pm, opt, s, qi, h);
  }
  s.end_tau.resize(tau.size());
  torques_from_state(pm, s, s.end_tau.data(), s.end_tau.size());
  s.end_pressure.resize(s.lines.size());
  for (std::size_t i = 0; i < s.lines.size(); ++i) s.end_pressure[i] = s.lines[i].pressure;
}

}  // namespace blaberus::pneumatics
