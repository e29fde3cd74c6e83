#pragma once
// PWM solenoid valves. A valve's command is a duty cycle in [0, 1] over the PWM period: it is
// commanded open from the start of each period for duty * period. The valve follows its command
// after an opening delay (seed: 2 ms) and a closing delay (seed: 5 ms).
//   switching model: the valve really opens and closes inside each period (ValveState).
//   averaged model:  the flow of a fully open valve times effective_duty(), which is the fraction
//                    of the period the valve is physically open with those delays.
// The interlock of a muscle's inlet/outlet pair lives in pneumatics/system.cpp (set_duties and
// the switching update), below every controller.
namespace blaberus::pneumatics {

struct ValveTiming {
  double period = 0.02;
  double open_delay = 2e-3;
  double close_delay = 5e-3;
};

// Physically open fraction of a period at this duty: 0 when the command is shorter than the
// opening delay, else (duty * period - open_delay + close_delay) / period, at most 1.
double effective_duty(double duty, const ValveTiming& t);

// The inverse: the commanded duty that opens the valve for `effective` of the period. Below the
// smallest opening the delays allow (a command just past the opening delay stays open for
// close_delay / period) it rounds to closed or to that smallest opening, whichever is nearer.
double duty_for_effective(double effective, const ValveTiming& t);

// Whether the PWM command is "open" at time t (periods start at t = 0).
bool pwm_command(double duty, double period, double t);

struct ValveState {
  bool accepted = false;  // the (interlocked) command the valve is following
  bool open = false;      // physically open
  double since = 0.0;     // time `accepted` last changed
  bool held = false;      // the command is held back by the interlock
};

// Follows `command` with the delays; call every substep with the current time.
void update_valve(ValveState& v, bool command, double t, const ValveTiming& timing);

}  // namespace blaberus::pneumatics
