# A design-variant study: air walking with the pre-planned tripod, the PD gains of every joint
# swept over a 3 x 2 grid (six variants, each a full run in its own folder), summarised by the
# joint and foot errors. Every variant runs as its own process, one per core by default.
#   blaberus study run scenarios/studies/air_walking_gains.yaml
schema_version: 1
name: air_walking_gains
description: Air walking, tripod, PD gains kp x kd, 4 s per variant.
task: study
seed: 1
study:
  base: ../air_walking_tripod.yaml
  set: {walking.duration: 4 s, walking.settle: 1.2 s, render: null}
  vary:
    - {key: joint_control.gains.kp, values: [4 rad^-1, 6 rad^-1, 8 rad^-1]}
    - {key: joint_control.gains.kd, range: {from: 0.1 s/rad, to: 0.3 s/rad, step: 0.2 s/rad}}
  metrics: [RF mean foot position error, RF.cf mean |error|, air per second at standard conditions]
