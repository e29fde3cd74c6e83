# Partially supported walking (seed section 8.4.1, figures 75-76): a vertical support carries half
# of the body weight, the legs the rest, as the seed did when the real robot could not carry
# itself; plastic tube feet.
#   blaberus run scenarios/supported_walking.yaml
schema_version: 1
name: supported_walking
description: Robot V walking with half its weight on a support, pre-planned tripod, tube feet, on Bullet (figures 75-76).
task: walking
backend: bullet
robot: robots/robot5.yaml
ik:
  method: nn
  weights: {front: ik/robot5_front.json, middle: ik/robot5_middle.json, rear: ik/robot5_rear.json}
gait:
  generator: tripod
  control_rate: 1 kHz
  log_rate: 100 Hz
  tripod: {period: 1.2 s, stance_fraction: 0.5}
pneumatics:
  force_model: sarosi
  valve_model: averaged
  substep: 1 ms
  tensioning_reflex: true
joint_control:
  kind: pd                   # the seed's chapter 7 conclusion: PD control of the air muscles
  gains: {kp: 6 rad^-1, kd: 0.3 s/rad}
  ground:                    # the set that holds the standing robot still (README: ground gains)
    gains: {kp: 6 rad^-1, kd: 0.8 s/rad}
  deadband: 2%
dynamics:
  physics_step: 1 ms
  feet: {type: tube}
  terrain: {kind: flat}
walking:
  mode: supported
  support_fraction: 0.5
  duration: 12 s
  settle: 2.4 s
  initial: {drop: 0.25 in, precharge: inverse_statics, pressure: 20 psi}
