# One pressure line's loop (the stance controller's, control/pressure_loop.h) on a blocked chamber:
# a 100 kPa step up and down against the same chamber with its one valve fully open (the
# valve-limited rise), and sinusoidal demands for the tracking bandwidth. The loop's settings are
# stance_control.pressure_loop's (the defaults, written out here).
schema_version: 1
name: pressure_step
description: RF.cf flexor line, blocked, 150 <-> 250 kPa gauge steps and 25 kPa sines under its pressure loop at 1 kHz.
task: pressure_step
robot: robots/robot5.yaml
pneumatics:
  force_model: sarosi
  valve_model: averaged
  substep: 0.5 ms
stance_control:
  pressure_loop: {time_constant: 10 ms, feedback: 0.5, band: 20 kPa, deadband: 1.5 kPa}
pressure_step:
  line: RF.cf.flexor
  from: 150 kPa       # gauge
  to: 250 kPa         # gauge
  step_time: 0.1 s
  duration: 0.6 s
  control_rate: 1 kHz
  frequencies: [1 Hz, 2 Hz, 5 Hz, 10 Hz, 20 Hz]
  amplitude: 25 kPa
  periods: 2          # fitted after one settling period
