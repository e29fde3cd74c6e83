# The step comes after the run has ended.
schema_version: 1
extends: ../../../scenarios/pressure_step.yaml
pressure_step:
  step_time: 0.7 s
