# The Cruse network (section 4.2, figures 36-38) from random leg phases: mechanisms 1, 2 and 5
# with the table 7 factors and the text's 60 ms timing. Air walking: every leg takes the same
# time for its stance (the rear legs' 4 in stroke at half the front legs' speed).
#   blaberus run scenarios/gait_cruse.yaml
schema_version: 1
name: gait_cruse
description: Cruse network gait from random initial phases, equal stance duration, NN IK on the kinematic plant (figures 37-38).
task: gait
seed: 7
robot: robots/robot5.yaml
ik:
  method: nn
  weights: {front: ik/robot5_front.json, middle: ik/robot5_middle.json, rear: ik/robot5_rear.json}
gait:
  generator: cruse
  duration: 20 s
  speed: 12 in/s
  swing_speed: 16 in/s
  policy: equal_stance_duration
  plant: {lag: 20 ms, delay: 0 s}
  cruse:
    timing: text
    magnitudes: {m1: -2 in, m2: 2 in, m5: 0.5 in}
