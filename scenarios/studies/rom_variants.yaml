# The same walking under each range-of-motion set of the seed's tables 10-13 (robot.default_rom):
# design (tables 2, 4, 6), desired (table 10), initial_measured, before_tuning and final
# (table 12), tuned (table 13). IK by MMP, which weights each joint toward the middle of the
# set's range, so every variant's IK fits its set (the shipped networks fit the design set only;
# `--set ik.method=nn --set ik.cache.train=true` trains networks per set instead, about 15 of them).
# Ground walking with the tripod on the seed's foot paths, which were laid out in the design ROM:
# every measured set leaves parts of them out of reach (the rear path needs RR.beta up to 21 deg
# past the final set's range, the front stance RF.ft 5-8 deg past every measured set's), so
# gait.workspace_margin is 45 deg here: each run warns with the excess (report.md), Bullet's joint
# limits hold the joints at their ranges' ends, and the feet fall short of the paths there. The
# study answers how the same walking fares when the joints stop where each set says.
#   blaberus study run scenarios/studies/rom_variants.yaml
schema_version: 1
name: rom_variants
description: Ground walking, tripod, under the ROM sets design / desired / initial_measured / before_tuning / final / tuned.
task: study
seed: 1
study:
  base: ../ground_walking_tripod.yaml
  set: {ik.method: mmp, gait.workspace_margin: 45 deg, render: null}
  vary:
    - {key: robot.default_rom, values: [design, desired, initial_measured, before_tuning, final, tuned]}
  metrics: [forward velocity, min body height, RF mean foot position error, RM mean foot position error, RR mean foot position error,
            RF.beta mean |error|, RM.cf mean |error|, min CF joint clearance in swing, "standing torque / capacity, worst joint",
            body bounce peak-to-peak]
