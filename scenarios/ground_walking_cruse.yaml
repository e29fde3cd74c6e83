# Ground walking with the Cruse network (seed section 7.2, figures 67, 68 and 69): Robot V
# is dropped from a small height onto a flat floor, its muscles precharged by the inverse statics
# to hold the start pose, and walks with the ground gain set. The seed's simulated robot walked
# 6.47 in/s with the Cruse network.
#   blaberus run scenarios/ground_walking_cruse.yaml
schema_version: 1
name: ground_walking_cruse
description: Robot V ground walking, Cruse network, NN IK, PD control, plastic tube feet, on Bullet (figures 67-69).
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
  settle: 4 s
  initial: {drop: 0.25 in, precharge: inverse_statics, pressure: 20 psi}
