# The tensioning reflex (seed 8.5.3, figures 83-86) as a study, on the seed's robot as
# scenarios/seed_tensioning_reflex.yaml has it: air walking with the tripod, the seed-faithful
# preset's P control and switching valves with the measured muscle (the Sarosi fit), buckling on,
# both runs from the start pose's precharge, the reflex off and on, at the shipped collapse force
# halved, as is and doubled. One run per variant: the walk is chaotic, so a single pair differs by
# a few percent either way; the `tensioning_reflex` task compares ensembles and adds the per-line
# slack and buckled times.
#   blaberus study run scenarios/studies/tensioning_reflex.yaml
schema_version: 1
name: tensioning_reflex_study
description: Air walking on the seed's robot, tripod, collapse force 22.5 / 45 / 90 N x reflex off/on, 8 s per variant.
task: study
seed: 1
study:
  base: ../seed_air_walking_tripod.yaml
  set: {walking.duration: 8 s, walking.settle: 0 s, pneumatics.force_model: sarosi, render: null}
  vary:
    - {key: robot.pneumatics.muscle_types.dmsp20.buckling.collapse_force, values: [22.5 N, 45 N, 90 N]}
    - {key: pneumatics.tensioning_reflex, values: [false, true]}
  metrics: [RF.gamma mean |error|, RF.beta mean |error|, RF.alpha mean |error|, RF.cf mean |error|, RF.ft mean |error|,
            RF mean foot position error, air per second at standard conditions]
