# The seed's pre-planned tripod (section 4.1, figures 33-34): RF, RR and LM against RM, LF and
# LR, a 1.2 s cycle with the tripods alternating every 0.6 s, on the kinematic plant through
# the trained networks.
#   blaberus run scenarios/gait_tripod.yaml
schema_version: 1
name: gait_tripod
description: Pre-planned tripod gait, 1.2 s cycle, NN IK on the ideal kinematic plant (figures 33-34).
task: gait
robot: robots/robot5.yaml
ik:
  method: nn
  weights: {front: ik/robot5_front.json, middle: ik/robot5_middle.json, rear: ik/robot5_rear.json}
gait:
  generator: tripod
  duration: 6 s
  control_rate: 1 kHz
  log_rate: 100 Hz
  tripod: {period: 1.2 s, stance_fraction: 0.5}
