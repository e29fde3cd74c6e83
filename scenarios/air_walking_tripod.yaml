# Air walking with the pre-planned tripod (seed sections 7.1.1-7.1.2, figures 62 and 64): the
# body is held high enough that no foot touches the ground, and every joint follows its desired
# trajectory through the whole chain gait -> NN IK -> P joint control -> valves -> muscles ->
# Bullet. The README's first command runs this scenario.
#   blaberus run scenarios/air_walking_tripod.yaml
schema_version: 1
name: air_walking_tripod
description: Robot V air walking, pre-planned tripod, NN IK, PD control of the air muscles, on Bullet (figures 62, 64).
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
  deadband: 2%
dynamics:
  physics_step: 1 ms
walking:
  mode: air
  duration: 20 s
  settle: 2.4 s
  figure_leg: RF
render:
  at: [1.2 s, 2.4 s]
  views: [iso]
