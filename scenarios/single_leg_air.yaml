# One leg in the air, closely: the right front leg's five joints and foot path at 1 kHz over
# four cycles with the body held (seed figure 62), switching valves (PWM edges resolved at
# 0.1 ms) instead of averaged ones, so the valve model's effect on tracking shows.
#   blaberus run scenarios/single_leg_air.yaml
schema_version: 1
name: single_leg_air
description: Right front leg in the air, switching valves, 1 kHz log, on Bullet (figure 62).
task: walking
backend: bullet
robot: robots/robot5.yaml
ik:
  method: nn
  weights: {front: ik/robot5_front.json, middle: ik/robot5_middle.json, rear: ik/robot5_rear.json}
gait:
  generator: tripod
  control_rate: 1 kHz
  log_rate: 1 kHz
  tripod: {period: 1.2 s, stance_fraction: 0.5}
pneumatics:
  force_model: sarosi
  valve_model: switching
  substep: 0.1 ms
  tensioning_reflex: true
joint_control:
  kind: pd                   # the seed's chapter 7 conclusion: PD control of the air muscles
  gains: {kp: 6 rad^-1, kd: 0.3 s/rad}
  deadband: 2%
dynamics:
  physics_step: 1 ms
walking:
  mode: air
  duration: 4.8 s
  settle: 2.4 s
  figure_leg: RF
