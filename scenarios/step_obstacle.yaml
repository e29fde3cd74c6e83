# Ground walking towards a 1 in step 18 in ahead of the body centre (the seed's terrain model
# could hold a step; its runs used a flat floor). Segment contacts with the step's edge are
# reported as events in walking_metrics.json.
#   blaberus run scenarios/step_obstacle.yaml
schema_version: 1
name: step_obstacle
description: Robot V walking onto a 1 in step, pre-planned tripod, on Bullet.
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
  terrain: {kind: step, step_x: 18 in, step_height: 1 in}
walking:
  mode: ground
  duration: 15 s
  settle: 2.4 s
  initial: {drop: 0.25 in, precharge: inverse_statics, pressure: 20 psi}
