# A tarsus below every tibia (seed 9.6: "A tarsus should be added to Robot V to raise its body
# higher and reduce CF ground contact"): ground walking with the tripod, tarsus length 0 (Robot V),
# 0.5 and 1 in on all six legs, straight on from the tibia. Each variant lowers every foot path
# (stance ground and swing top) by its tarsus length, so the joints work about where Robot V's do
# and the body rides higher by about that much. IK by MMP (exact for any geometry; the networks'
# training boxes follow the seed's paths, which this study lowers). ASSUMPTION: the tarsus weighs
# what the front tibia does per inch (table 8: 0.2296 lb over 5.8 in, 0.04 lb/in); its mass comes off the body's, the robot's
# total_mass kept at 33 lb. The design ROM barely holds the lowered paths: at 1 in the rear AEP
# needs RR.beta 7.9 deg and the middle swing top RM.cf 5.3 deg past their ranges
# (gait.workspace_margin 8 deg here, the default 5; Bullet's joint limits stop the joints at the
# range's ends, so those feet fall short of the path there); at 2 in RR.beta needs 11.5 deg.
#   blaberus study run scenarios/studies/tarsus.yaml
schema_version: 1
name: tarsus
description: Ground walking, tripod, a straight tarsus of 0 / 0.5 / 1 in below every tibia, the foot paths lowered by the same length.
task: study
seed: 1
study:
  base: ../ground_walking_tripod.yaml
  set: {ik.method: mmp, gait.workspace_margin: 8 deg, render: {at: [2.4 s], views: [side]}}
  vary:
    - keys: [robot.legs.front.tarsus, robot.legs.middle.tarsus, robot.legs.rear.tarsus,
             gait.front.ground, gait.front.zmax, gait.middle.ground, gait.middle.zmax, gait.rear.ground, gait.rear.zmax]
      values:
        - [null, null, null, -8.8125 in, -4.8125 in, -8 in, -6 in, -8 in, -6 in]
        - [{length: 0.5 in, mass: 0.02 lb}, {length: 0.5 in, mass: 0.02 lb}, {length: 0.5 in, mass: 0.02 lb},
           -9.3125 in, -5.3125 in, -8.5 in, -6.5 in, -8.5 in, -6.5 in]
        - [{length: 1 in, mass: 0.04 lb}, {length: 1 in, mass: 0.04 lb}, {length: 1 in, mass: 0.04 lb},
           -9.8125 in, -5.8125 in, -9 in, -7 in, -9 in, -7 in]
  metrics: [forward velocity, min body height, min CF joint clearance in swing, RM min CF joint clearance in swing, min coxa I end clearance in swing,
            ground contacts of femur, ground contacts of coxa_II, ground contacts of tibia, body bounce peak-to-peak, RM mean foot position error,
            "standing torque / capacity, worst joint"]
