# Tests' study: three variants, the middle one faults at once (a divergence guard no motion passes);
# the others render one snapshot each, for the study's contact sheet.
schema_version: 1
name: one_fails
task: study
study:
  base: ../../../scenarios/air_walking_tripod.yaml
  set: {walking.duration: 1 s, walking.settle: 0.4 s, render: {at: [0.5 s], views: [iso]}}
  vary:
    - {key: dynamics.divergence.max_kinetic_energy, values: [1e6 J, 1e-6 J, 1e5 J]}
  metrics: [RF mean foot position error]
