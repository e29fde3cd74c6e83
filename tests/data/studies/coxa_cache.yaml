# Tests' study: two variants of one straight-coxa geometry on two workers, so both want the same
# front-leg network from the IK cache at once (tiny training settings keep it quick).
schema_version: 1
name: coxa_cache
task: study
seed: 1
study:
  base: ../../../scenarios/air_walking_tripod.yaml
  set:
    walking.duration: 0.6 s
    walking.settle: 0.3 s
    render: null
    robot.legs.front.coxa_inclination: 0 deg
    robot.rom.design.RF.gamma: [-40 deg, 5 deg]
    robot.rom.design.LF.gamma: [-5 deg, 40 deg]
    dynamics.sensors.enabled: false
    ik.cache.train: true
    ik.cache.front: {x: [-1 in, 9 in], y: [-11 in, -9 in], z: [-10 in, -4 in], spacing: 1 in}
    ik.cache.hidden: 8
    ik.cache.max_iterations: 20
    ik.cache.restarts: 1
  vary:
    - {key: joint_control.gains.kp, values: [4 rad^-1, 6 rad^-1]}
  metrics: [RF mean foot position error]
