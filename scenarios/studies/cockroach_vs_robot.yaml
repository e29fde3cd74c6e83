# The robot's joint angles against the cockroach's (seed 9.5, equation 46, table 13, figures
# 95-107): air walking and partially supported walking with the tripod, the same gait, gains and
# duration; each variant compares the desired and measured angles of the right legs' joints with
# the animal's walking range (table 13's "animal walking", the robot file's ROM set `animal`)
# and the desired ROM (set `desired`), in Robot V's convention, as table 13 is written
# (`convention: cockroach` draws them in equation 46's). Each variant writes animal_range.csv,
# figures/animal_range.png and figures/animal_range_<LEG>_<joint>.png; the summary counts the
# joints short of the animal's range and says by how much each falls short (both ends, deg).
#   blaberus study run scenarios/studies/cockroach_vs_robot.yaml
schema_version: 1
name: cockroach_vs_robot
description: Air and supported walking, tripod, 12 s; the right legs' joint angles against the cockroach's walking range (table 13).
task: study
seed: 1
study:
  base: ../supported_walking.yaml      # its ground gains are unused in the air (joint_control.ground)
  set:
    walking.duration: 12 s
    walking.settle: 2.4 s
    render: null
    output.animal_comparison: {rom: animal, reference_rom: desired, convention: engine, legs: [RF, RM, RR]}
  vary:
    - {key: walking.mode, values: [air, supported]}
  metrics: [joints short of the animal range, "animal range covered, mean over the joints",
            RF.gamma short of the animal range, RF.beta short of the animal range, RF.alpha short of the animal range,
            RF.cf short of the animal range, RF.ft short of the animal range,
            RM.beta short of the animal range, RM.alpha short of the animal range, RM.cf short of the animal range,
            RM.ft short of the animal range,
            RR.beta short of the animal range, RR.cf short of the animal range, RR.ft short of the animal range]
