# Standing: Robot V dropped onto the floor in the standing pose, muscles precharged by the inverse
# statics, holding the pose with the ground gains. Shows whether the muscles carry the robot.
#   blaberus run scenarios/standing.yaml
schema_version: 1
name: standing
description: Robot V holding the standing pose on the floor, on Bullet.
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
  mode: standing
  duration: 5 s
  settle: 1 s
  initial: {pose: poses/standing.yaml, drop: 0.25 in, precharge: inverse_statics, pressure: 20 psi}
