# The tensioning reflex (seed 8.5.3, figures 83-86) as a study: air walking with the tripod,
# buckling on, every muscle vented at the start (the same initial state with and without the
# reflex), the reflex off and on, at the shipped collapse force halved, as is and doubled. The
# summary puts the RF joint and foot errors of the six variants side by side; the
# `tensioning_reflex` task (scenarios/tensioning_reflex.yaml) adds the per-line buckled time.
#   blaberus study run scenarios/studies/tensioning_reflex.yaml
schema_version: 1
name: tensioning_reflex_study
description: Air walking, tripod, vented start, collapse force 22.5 / 45 / 90 N x reflex off/on, 8 s per variant.
task: study
seed: 1
study:
  base: ../air_walking_tripod.yaml
  set: {walking.duration: 8 s, walking.settle: 0 s, walking.initial.precharge: none, render: null}
  vary:
    - {key: robot.pneumatics.muscle_types.dmsp20.buckling.collapse_force, values: [22.5 N, 45 N, 90 N]}
    - {key: pneumatics.tensioning_reflex, values: [false, true]}
  metrics: [RF.gamma mean |error|, RF.beta mean |error|, RF.alpha mean |error|, RF.cf mean |error|, RF.ft mean |error|,
            RF mean foot position error, air per second at standard conditions]
