# The front beta's moment arms (seed 10.3.3, figure 111: "the moment arm of the extensor is too
# small to produce enough joint torque" to carry the body): Robot V standing on the floor with
# one front beta line's arm at 0.25, 0.5, 0.75 and 1.25 in, the other at the shipped 1 in
# (robot.pneumatics.joints.front.beta.{flexor,extensor}.moment_arm), and both at 1 in. Per
# variant: the standing torque the inverse statics needs at RF.beta and LF.beta against the most
# the pair gives at the supply pressure, at the start pose and at the weakest angle of the ROM,
# and whether the robot holds its standing height. Both lines are swept because the seed does not
# say which way its extensor turns beta; in this file the load of standing turns beta toward
# larger angles, the flexor's side. The seed gives no moment arms: every number here rests on the
# robot file's assumed ones.
#   blaberus study run scenarios/studies/front_beta_moment_arm.yaml
schema_version: 1
name: front_beta_moment_arm
description: Standing on the floor, one front beta line's moment arm 0.25 .. 1.25 in, the other 1 in; torque needed against torque available.
task: study
seed: 1
study:
  base: ../standing.yaml
  vary:
    - keys: [robot.pneumatics.joints.front.beta.flexor.moment_arm, robot.pneumatics.joints.front.beta.extensor.moment_arm]
      values:
        - [1 in, 1 in]
        - [1 in, 0.25 in]
        - [1 in, 0.5 in]
        - [1 in, 0.75 in]
        - [1 in, 1.25 in]
        - [0.25 in, 1 in]
        - [0.5 in, 1 in]
        - [0.75 in, 1 in]
        - [1.25 in, 1 in]
  metrics: [RF.beta standing torque / capacity, RF.beta standing torque / capacity at the weakest angle, LF.beta standing torque / capacity,
            "standing torque / capacity, worst joint", "joints short of torque standing, at the start pose", min body height, max |pitch|, fell,
            RF.beta mean |error|]
