# The coxa redesign (seed 9.4, 9.6, 10.3.1): Robot V's 32.16 deg inclined coxa I against
# straighter ones down to Robot III's outstretched coxa (0 deg), ground walking with the tripod.
# Each variant shifts the front gamma range by (32.16 deg - inclination) at the same 40 deg width
# (10.3.1: "the Gamma joint rotation should be shifted"): at 0 deg it is -20..20 deg, table 2's
# printed range. Each geometry gets a front-leg IK network trained for it on first use
# (ik.cache); the middle and rear legs keep the shipped networks. The joint sensors are off in
# every variant, Robot V's included: table 11 was calibrated on the inclined coxa's gamma.
#   blaberus study run scenarios/studies/coxa_redesign.yaml
schema_version: 1
name: coxa_redesign
description: Ground walking, tripod, front coxa inclination 32.16 (Robot V) .. 0 deg (Robot III) with the gamma range shifted.
task: study
seed: 1
study:
  base: ../ground_walking_tripod.yaml
  # Coxa I drawn from each variant's own geometry (the shipped mesh fits the inclined coxa only);
  # one snapshot per variant makes the study's contact sheet, the variants side by side.
  set: {dynamics.sensors.enabled: false, ik.cache.train: true, robot.meshes.legs.front.coxa_I: null, render: {at: [2.4 s], views: [side]}}
  vary:
    - keys: [robot.legs.front.coxa_inclination, robot.rom.design.RF.gamma, robot.rom.design.LF.gamma]
      values:
        - [32.16226 deg, [-52.16 deg, -12.16 deg], [12.16 deg, 52.16 deg]]
        - [24 deg, [-44 deg, -4 deg], [4 deg, 44 deg]]
        - [16 deg, [-36 deg, 4 deg], [-4 deg, 36 deg]]
        - [8 deg, [-28 deg, 12 deg], [-12 deg, 28 deg]]
        - [0 deg, [-20 deg, 20 deg], [-20 deg, 20 deg]]
  metrics: [forward velocity, RF min CF joint clearance in swing, min CF joint clearance in swing, min coxa I end clearance in swing, min FT joint clearance in swing,
            ground contacts of femur, ground contacts of coxa_I, ground contacts of coxa_II, min body height, RF.beta mean |error|,
            RF mean foot position error, body bounce peak-to-peak, RF foot forward reach, RF beta range per swing,
            "total |joint torque| standing, inverse statics at the start pose"]
