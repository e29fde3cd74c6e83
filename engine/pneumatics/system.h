#pragma once
// The pneumatic run state and how it advances: per pressure line its air mass, pressure and
// volume and its two valves; the shared supply line; interlock counters. A plant integrates it
// in substeps inside each of its own steps:
//
//   PneumaticState s = initial_state(pm, q);              // muscles at atmospheric pressure
//   set_duties(pm, s, duties);                             // at the control rate: 4 per joint
//   advance(pm, opt, s, q, qdot, physics_dt, tau);         // per physics step; tau = mean torque
//
// Model / state split: PneumaticModel is never changed; everything that changes is here.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "pneumatics/pneumatic_model.h"

namespace blaberus::pneumatics {

struct PneumaticOptions {
  dsl::ValveModelKind valve_model = dsl::ValveModelKind::Averaged;
  double substep = 5e-4;  // [s]
};

struct LineState {
  double pressure = 0;  // [Pa, absolute]
  double mass = 0;      // air in the line and its muscles [kg]
  double volume = 0;    // [m^3]
  double duty[2] = {0, 0};   // interlocked commands: inlet, outlet
  ValveState valve[2];       // switching model only
  double flow[2] = {0, 0};   // last substep: mass flow in through the inlet, out through the outlet [kg/s]
};

struct InterlockEvent {
  double t = 0;
  int line = 0;
};

struct PneumaticState {
  double t = 0;
  std::vector<LineState> lines;
  double supply_pressure = 0;  // [Pa, absolute], what the inlet valves see
  double supply_flow = 0;      // through the regulator, last substep [kg/s]
  double supply_mass = 0;      // through the regulator since initial_state, every substep summed [kg]
  std::uint64_t interlock_conflicts = 0;  // commands asking inlet and outlet of one line open together
  std::uint64_t interlock_deferrals = 0;  // openings held back while the other valve was still open
  std::vector<InterlockEvent> interlock_log;  // the first kInterlockLogSize conflicts
  // Geometry of the last step, muscles and their spans in line order: contraction per muscle,
  // and per span the torque per newton of tension (eq. 44's efficiency * r cos(theta), signed).
  std::vector<double> contraction, lever;
  std::vector<double> scratch_q;  // advance()'s work space
  // advance()'s torque at the end of its last substep and the line pressures it came from: the
  // next step's start, unless something has set the pressures since.
  std::vector<double> end_tau, end_pressure;
};
inline constexpr std::size_t kInterlockLogSize = 1000;

// Every line at `gauge_pressures[line]` (or atmospheric when empty), the supply at the regulator.
PneumaticState initial_state(const PneumaticModel& pm, std::span<const double> q, std::span<const double> gauge_pressures = {});

// Takes the controller's duties (valve_index order: 4 per joint, flexor inlet/outlet, extensor
// inlet/outlet), clamped to [0, 1]. The interlock: a line asked to open inlet and outlet at once
// keeps both closed (air trapped); the request is counted and logged.
void set_duties(const PneumaticModel& pm, PneumaticState& s, std::span<const double> duties);

// One substep of length dt with the joints at q (model convention).
void step(const PneumaticModel& pm, const PneumaticOptions& opt, PneumaticState& s, std::span<const double> q, double dt);

// Joint torques from the current pressures at q (eq. 44 summed over muscles, with efficiency).
void joint_torques(const PneumaticModel& pm, const PneumaticState& s, std::span<const double> q, std::span<double> tau);
double line_gauge_pressure(const PneumaticModel& pm, const PneumaticState& s, int line);

// A plant step of length dt in substeps of opt.substep (the last one shorter), the joints moving
// linearly from q with velocity qdot; tau receives the joint torque at the step's start (the
// joints at q, the pressures as they are): the torque to hold over the rigid-body step.
void advance(const PneumaticModel& pm, const PneumaticOptions& opt, PneumaticState& s, std::span<const double> q,
             std::span<const double> qdot, double dt, std::span<double> tau);

// Volume of a line (its muscles at q, plus tube and fittings).
double line_volume(const PneumaticModel& pm, const PressureLine& line, const double* q);

// The chamber update shared by lines and the test rig: the volume change first (polytropic,
// exact for a closed chamber: p V^n stays constant), then the mass that flowed in (positive) or
// out, carried in at t_in [K].
struct Chamber {
  double p = 0, m = 0, v = 0;
};
void update_chamber(Chamber& c, double v_new, double dm, double t_in, double n);

// One substep of a chamber between the supply and the atmosphere: the volume change to v_new,
// then the air through the open fractions of its inlet and outlet (`open`: inlet, outlet in
// [0, 1]) at the pressure and temperature after the volume change; an explicit step never
// carries it past the supply pressure or below atmospheric.
// Every pressure line takes this step, and so does the actuator rig's single muscle.
struct ChamberGas {
  FlowLaw flow;
  double temperature = 293.15;   // [K] of the supply air
  double atmosphere = 101325.0;  // [Pa, absolute]
  double polytropic_exponent = 1.2;
};
struct ChamberFlow {
  double in = 0, out = 0;  // [kg] through the inlet and the outlet over the substep
};
ChamberFlow step_chamber(Chamber& c, double v_new, const std::array<double, 2>& open, double supply, const ChamberGas& gas, double dt);

}  // namespace blaberus::pneumatics
