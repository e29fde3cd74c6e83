# A three-dimensional swing (seed 9.6: "A three dimensional footpath should be considered rather
# than the current planar paths"): ground walking with the tripod, every leg's swing bulging
# outward (away from the body) by 0 (the seed's planar paths), 1, 2 and 3 in at mid-swing
# (gait.<type>.bulge); stance stays the seed's straight line.
#   blaberus study run scenarios/studies/foot_path_3d.yaml
schema_version: 1
name: foot_path_3d
description: Ground walking, tripod, the swing bulging outward by 0 / 1 / 2 / 3 in at mid-swing on every leg.
task: study
seed: 1
study:
  base: ../ground_walking_tripod.yaml
  set: {render: null}
  vary:
    - keys: [gait.front.bulge, gait.middle.bulge, gait.rear.bulge]
      values:
        - [0 in, 0 in, 0 in]
        - [1 in, 1 in, 1 in]
        - [2 in, 2 in, 2 in]
        - [3 in, 3 in, 3 in]
  metrics: [forward velocity, min body height, min CF joint clearance in swing, RM min CF joint clearance in swing, RF min CF joint clearance in swing,
            min FT joint clearance in swing, ground contacts of femur, ground contacts of coxa_II, RM mean foot position error, body bounce peak-to-peak]
