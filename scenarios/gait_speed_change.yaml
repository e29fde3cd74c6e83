# The Cruse network adapting to a speed change: 12 in/s (a tripod), then 8 in/s from t = 10 s.
# The stance speed ramps to the new command, the period grows, and the legs keep one step per
# cycle each but leave the tripod for a slower back-to-front wave (see the README).
#   blaberus run scenarios/gait_speed_change.yaml
schema_version: 1
name: gait_speed_change
description: Cruse gait, commanded stance speed 12 in/s then 8 in/s at 10 s.
task: gait
seed: 7
robot: robots/robot5.yaml
ik:
  method: nn
  weights: {front: ik/robot5_front.json, middle: ik/robot5_middle.json, rear: ik/robot5_rear.json}
gait:
  generator: cruse
  duration: 24 s
  speed: 12 in/s
  swing_speed: 16 in/s
  timeline:
    - {at: 10 s, speed: 8 in/s}
