# Tests' study: six variants over two keys (a list and a range), short air walking runs.
schema_version: 1
name: two_keys
task: study
seed: 3
study:
  base: ../../../scenarios/air_walking_tripod.yaml
  set: {walking.duration: 1 s, walking.settle: 0.4 s, render: null}
  vary:
    - {key: joint_control.gains.kp, values: [4 rad^-1, 6 rad^-1, 8 rad^-1]}
    - {key: joint_control.gains.kd, range: {from: 0.1 s/rad, to: 0.3 s/rad, step: 0.2 s/rad}}
  metrics: [RF mean foot position error, RF.cf mean |error|]
