# Ground walking with the pre-planned tripod (seed section 7.1, figures 63, 64 and 65): Robot V
# is dropped from a small height onto a flat floor, its muscles precharged by the inverse statics
# to hold the start pose, and walks with the ground gain set. The seed's simulated robot walked
# 7.32 in/s with a body bounce of 12 % of body height.
#   blaberus run scenarios/ground_walking_tripod.yaml
schema_version: 1
name: ground_walking_tripod
description: Robot V ground walking, pre-planned tripod, NN IK, PD control, plastic tube feet, on Bullet (figures 63-65).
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
  mode: ground
  duration: 12 s
  settle: 2.4 s
  initial: {drop: 0.25 in, precharge: inverse_statics, pressure: 20 psi}
