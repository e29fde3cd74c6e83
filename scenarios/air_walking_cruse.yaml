# Air walking with the Cruse network (seed section 7.2, figures 66 and 68): the body is held
# high enough that no foot touches the ground; the network forms its gait from the scenario's
# random initial phases (seed: 1).
#   blaberus run scenarios/air_walking_cruse.yaml
schema_version: 1
name: air_walking_cruse
description: Robot V air walking, Cruse network, NN IK, PD control of the air muscles, on Bullet (figures 66, 68).
task: walking
backend: bullet
robot: robots/robot5.yaml
ik:
  method: nn
  weights: {front: ik/robot5_front.json, middle: ik/robot5_middle.json, rear: ik/robot5_rear.json}
gait:
  generator: cruse
  control_rate: 1 kHz
  log_rate: 100 Hz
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
  settle: 4 s
  figure_leg: RF
