// Issue 14, consistent muscle energy: over a random history of inflow, outflow and length on one
// chamber, the air's work equals the tension's work on the load plus the energy the law's
// elastic term stores (and it would not with eq. 39's braid-angle volume); the outflow of a
// chamber compressed while venting follows a fine-step reference; the supply's air use is the
// integral over every substep and balances the manifold and the lines.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <numbers>
#include <random>

#include "pneumatics/system.h"
#include "seam/commands.h"
#include "sim/bullet_plant.h"
#include "sim/robot_dynamics.h"
#include "pneumatics_test_robot.h"

namespace blaberus::pneumatics {
namespace {

using K = dsl::ForceModelKind;
using Volume = std::function<double(double h)>;

ChamberGas gas_of(const PneumaticModel& pm) { return {pm.flow, pm.temperature, pm.atmosphere, pm.polytropic_exponent}; }

struct Balance {
  double air_work = 0;       // integral of (p - p_atm) dV [J]: gauge, the atmosphere's share is done on the outside
  double tension_work = 0;   // integral of F d(-l) [J]: what the muscle gives the load
  double stored = 0;         // change of elastic_energy() [J]
  double scale = 0;          // integral of |(p - p_atm) dV| [J], the yardstick of the residual
  double mass_moved = 0;     // air through both valves [kg]
  int slack_steps = 0;       // steps at which the muscle pulled nothing
  double residual() const { return air_work - tension_work - stored; }
};

// One muscle (l0, its fittings) between the supply and the atmosphere for `steps` steps of dt:
// its contraction wanders over [h_lo, h_hi] at random speeds, its valves open and close at
// random, and the pressure is kept in [p_lo, supply] gauge (an inlet opens below p_lo). The
// chamber's volume is `volume` (plus the fittings); the force is the law's muscle_force().
Balance random_history(const PneumaticModel& pm, K kind, const Volume& volume, double h_lo, double h_hi, double p_lo, std::uint32_t seed) {
  const auto& m = pm.types[0];
  const auto gas = gas_of(pm);
  const double l0 = 0.127, dt = 1e-5, n = gas.polytropic_exponent, supply = pm.supply.regulator_absolute;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double h = 0.5 * (h_lo + h_hi), hdot = 0;
  Chamber c{gas.atmosphere + p_lo + 1e5, 0, volume(h) + m.fitting_volume};
  c.m = c.p * c.v / (kGasConstantAir * gas.temperature);
  std::array<double, 2> open{0, 0};
  Balance b;
  const double u0 = elastic_energy(m, kind, l0, h);
  for (int k = 0; k < 200000; ++k) {
    if (k % 300 == 0) {
      hdot = (2 * u(rng) - 1) * 1.5;  // up to 1.5 /s: a muscle's stroke in a tenth of a second
      const double x = u(rng);
      open = x < 0.35 ? std::array<double, 2>{u(rng), 0} : x < 0.7 ? std::array<double, 2>{0, u(rng)} : std::array<double, 2>{0, 0};
    }
    if (c.p - gas.atmosphere < p_lo) open = {1, 0};
    double h_new = h + hdot * dt;
    if (h_new < h_lo || h_new > h_hi) {
      hdot = -hdot;
      h_new = h + hdot * dt;
    }
    const double pg1 = c.p - gas.atmosphere, v1 = c.v, v2 = volume(h_new) + m.fitting_volume;
    const double f1 = muscle_force(m, kind, pg1, h);
    const double p_vol = c.p * std::pow(v1 / v2, n);  // the chamber's volume change (step_chamber's first part)
    const double f2 = muscle_force(m, kind, p_vol - gas.atmosphere, h_new);
    const double w = (c.p * v1 - p_vol * v2) / (n - 1) - gas.atmosphere * (v2 - v1);  // exact along the polytrope
    b.air_work += w;
    b.scale += std::abs(w);
    b.tension_work += 0.5 * (f1 + f2) * l0 * (h_new - h);  // trapezoid: -dl = l0 dh
    b.slack_steps += f1 <= 0.0;
    const ChamberFlow f = step_chamber(c, v2, open, supply, gas, dt);
    b.mass_moved += std::abs(f.in) + std::abs(f.out);
    h = h_new;
  }
  b.stored = elastic_energy(m, kind, l0, h) - u0;
  return b;
}

// Eq. 39's cylinder at the braid angle (the engine's volume before issue 14), for the control.
Volume braid_volume(const MuscleType& m, double l0) {
  return [&m, l0](double h) {
    const double g = 1 - h, c2 = std::pow(std::cos(m.alpha0), 2), s2 = std::pow(std::sin(m.alpha0), 2);
    return std::numbers::pi * m.r0 * m.r0 * std::max(1e-6, 1 - c2 * g * g) / s2 * l0 * g;
  };
}

TEST(MuscleEnergy, AirWorkIsTensionWorkPlusStoredEnergyOverRandomFlows) {
  // Gauge work (p - p_atm) dV against F d(-l) + dU. Tolerance 1e-3 of the integral of |p dV|;
  // what is left is the trapezoid's error in F dl, of order (dh)^2.
  constexpr double kTolerance = 1e-3;
  for (const auto kind : {K::TonduLopez, K::Sarosi}) {
    const auto r = test::pneumatic_robot5(kind);
    const auto& m = r.pm.types[0];
    const double l0 = 0.127;
    // Eq. 40 (no elastic term) over the whole stroke and from atmospheric up, slack beyond its
    // free length included. Sarosi where the supply keeps it taut: its elastic term would push
    // a slack muscle, and a slack muscle does no work (the model's limit, see force_model.h).
    const bool tl = kind == K::TonduLopez;
    const double h_lo = -m.max_stretch, h_hi = tl ? m.max_contraction : 0.18, p_lo = tl ? 0.0 : 3.8e5;
    const auto b = random_history(r.pm, kind, [&](double h) { return muscle_volume(m, kind, l0, h); }, h_lo, h_hi, p_lo, 7);
    const char* name = tl ? "tondu_lopez" : "sarosi";
    std::cout << name << ": air work " << b.air_work << " J, tension work " << b.tension_work << " J, stored " << b.stored
              << " J, residual " << b.residual() << " J of " << b.scale << " J moved (" << b.residual() / b.scale << ")\n";
    EXPECT_GT(b.mass_moved, 20 * r.pm.atmosphere * muscle_volume(m, kind, l0, 0) / (kGasConstantAir * r.pm.temperature)) << name;
    EXPECT_NEAR(b.residual(), 0.0, kTolerance * b.scale) << name;
    if (tl) EXPECT_GT(b.slack_steps, 1000) << "the history crosses eq. 40's free length";
    else EXPECT_EQ(b.slack_steps, 0) << "the history keeps the Sarosi muscle taut";
    if (!tl) EXPECT_GT(std::abs(b.stored), 0.01 * b.scale) << "the elastic term matters";

    // The control: the same history against eq. 39's braid-angle volume does not balance.
    const auto old = random_history(r.pm, kind, braid_volume(m, l0), h_lo, h_hi, p_lo, 7);
    std::cout << name << " with eq. 39's volume at alpha0: residual " << old.residual() / old.scale << " of the work moved\n";
    EXPECT_GT(std::abs(old.residual()), 10 * kTolerance * old.scale) << name;
  }
}

// A chamber of `v0` at `p0` [Pa, absolute], halved in volume over `duration` while its outlet
// is fully open, in steps of dt. Returns the pressure at every `sample` seconds.
// `lagged`: the flow computed at the temperature before the volume change (the old ordering).
std::vector<double> vent_while_compressing(const PneumaticModel& pm, double dt, double sample, bool lagged) {
  const auto gas = gas_of(pm);
  const double v0 = 3e-5, p0 = 6e5, duration = 0.04, n = gas.polytropic_exponent;
  Chamber c{p0, p0 * v0 / (kGasConstantAir * gas.temperature), v0};
  std::vector<double> p;
  const auto steps = static_cast<int>(std::llround(duration / dt)), every = static_cast<int>(std::llround(sample / dt));
  for (int k = 1; k <= steps; ++k) {
    const double v_new = v0 * (1 - 0.5 * k * dt / duration);
    if (!lagged) {
      (void)step_chamber(c, v_new, {0, 1}, pm.supply.regulator_absolute, gas, dt);
    } else {
      // step_chamber before issue 14: p after the volume change, T before it.
      const double tc = c.p * c.v / (c.m * kGasConstantAir);
      const double p_vol = c.p * std::pow(c.v / v_new, n);
      double out = mass_flow(gas.flow, p_vol, tc, gas.atmosphere, gas.temperature) * dt;
      out = std::min(out, (p_vol - gas.atmosphere) * c.m / (n * p_vol));
      c.p = p_vol;
      c.v = v_new;
      update_chamber(c, v_new, -out, gas.temperature, n);
    }
    if (k % every == 0) p.push_back(c.p);
  }
  return p;
}

TEST(ChamberOutflow, VentingWhileCompressedFollowsTheFineStepReference) {
  // The air leaves at the state after the step's volume change. Against a 1e-7 s reference, at
  // the plant's substep and coarser, the pressure history is closer than with the old ordering
  // (the temperature before the change paired with the pressure after it): measured 8 % closer
  // at every step; what is left is the explicit outflow step's own error, under 1 % of the
  // pressure at 0.5 ms.
  const auto r = test::pneumatic_robot5();
  const double sample = 2e-3;
  const auto ref = vent_while_compressing(r.pm, 1e-7, sample, false);
  for (const double dt : {5e-4, 1e-3, 2e-3}) {
    double now = 0, lag = 0;
    const auto a = vent_while_compressing(r.pm, dt, sample, false), b = vent_while_compressing(r.pm, dt, sample, true);
    ASSERT_EQ(a.size(), ref.size());
    for (std::size_t i = 0; i < ref.size(); ++i) {
      now = std::max(now, std::abs(a[i] - ref[i]));
      lag = std::max(lag, std::abs(b[i] - ref[i]));
    }
    std::cout << "dt " << dt << " s: largest pressure error " << now << " Pa after the volume change, " << lag << " Pa before it\n";
    EXPECT_LT(now, 0.95 * lag) << dt;
    if (dt <= 5e-4) EXPECT_LT(now, 0.01 * (ref.front() - r.pm.atmosphere)) << dt;
  }
}

TEST(AirUse, SupplyMassIsEverySubstepsRegulatorFlowAndBalancesTheAir) {
  // Random duties (switching valves, so flows jump within a plant step) and moving joints: the
  // accumulated supply mass is what the manifold gained plus what the inlets drew, and the
  // lines' air is what they drew less what they vented.
  const auto r = test::pneumatic_robot5();
  const auto& pm = r.pm;
  auto q = test::mid_rom(pm);
  auto s = initial_state(pm, q);
  const double kRT = kGasConstantAir * pm.temperature;
  const double manifold0 = s.supply_pressure * pm.supply.line_volume / kRT;
  double lines0 = 0;
  for (const auto& l : s.lines) lines0 += l.mass;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> d(static_cast<std::size_t>(pm.valve_count()));
  const PneumaticOptions opt{dsl::ValveModelKind::Switching, 5e-4};
  double drawn = 0, vented = 0, sampled = 0;
  std::vector<double> qdot(q.size());
  std::vector<double> tau(q.size());
  for (int k = 0; k < 400; ++k) {  // 0.4 s of 1 ms plant steps
    if (k % 20 == 0) {
      for (std::size_t i = 0; i < d.size(); i += 2) {
        const double x = u(rng);
        d[i] = x < 0.4 ? u(rng) : 0.0;
        d[i + 1] = x > 0.7 ? u(rng) : 0.0;
      }
      set_duties(pm, s, d);
      for (std::size_t j = 0; j < qdot.size(); ++j) qdot[j] = (2 * u(rng) - 1) * 0.5;
    }
    // Substep by substep as advance() takes them, to see every line's flow.
    for (int i = 0; i < 2; ++i) {
      for (std::size_t j = 0; j < q.size(); ++j) q[j] += qdot[j] * 5e-4;
      step(pm, opt, s, q, 5e-4);
      for (const auto& l : s.lines) {
        drawn += l.flow[0] * 5e-4;
        vented += l.flow[1] * 5e-4;
      }
    }
    sampled += s.supply_flow * 1e-3;  // the old air use: the last substep's flow for the whole step
  }
  double lines = 0;
  for (const auto& l : s.lines) lines += l.mass;
  const double manifold = s.supply_pressure * pm.supply.line_volume / kRT;
  ASSERT_GT(drawn, 1e-4);
  EXPECT_NEAR(s.supply_mass, manifold - manifold0 + drawn, 1e-9 * s.supply_mass);
  EXPECT_NEAR(lines - lines0, drawn - vented, 1e-9 * drawn);
  std::cout << "air used " << s.supply_mass << " kg; the last substep's flow sampled per 1 ms step gives " << sampled << " kg\n";
  EXPECT_GT(std::abs(sampled - s.supply_mass), 1e-3 * s.supply_mass) << "the sampling this replaces was off";
}

TEST(AirUse, BulletPlantCountsEverySubstep) {
  // The plant's air use over 0.3 s of inlets pulsing (switching valves, 1 ms physics steps of two
  // substeps, outlets shut): what the manifold lost and the lines gained, to rounding.
  const auto r = test::pneumatic_robot5();
  sim::BulletPlantOptions o;
  o.mode = sim::BodyMode::Held;
  o.pneumatic = {dsl::ValveModelKind::Switching, 5e-4};
  o.initial_q = test::mid_rom(r.pm);
  const auto rd = sim::robot_dynamics(r.model);
  sim::BulletPlant plant(r.model, &r.pm, rd, o, {}, seam::Clock::from_hz(1000));
  const auto s0 = initial_state(r.pm, o.initial_q);
  seam::Commands c(plant.layout());
  for (int j = 0; j < c.joint_count(); ++j) c.set_duties(j, {0.3 + 0.1 * (j % 5), 0, 0.25 + 0.1 * (j % 3), 0});
  plant.write(c);
  plant.advance(300);
  ASSERT_FALSE(plant.faulted());
  const auto& s = *plant.pneumatic_state();
  double gained = 0;
  for (std::size_t i = 0; i < s.lines.size(); ++i) gained += s.lines[i].mass - s0.lines[i].mass;
  const double manifold = (s.supply_pressure - s0.supply_pressure) * r.pm.supply.line_volume / (kGasConstantAir * r.pm.temperature);
  ASSERT_GT(gained, 1e-4);
  EXPECT_NEAR(plant.air_used_kg(), gained + manifold, 1e-9 * gained);
}

}  // namespace
}  // namespace blaberus::pneumatics
