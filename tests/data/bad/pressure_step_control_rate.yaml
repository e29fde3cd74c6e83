# 3 kHz is not a whole number of 0.5 ms substeps.
schema_version: 1
extends: ../../../scenarios/pressure_step.yaml
pressure_step:
  control_rate: 3 kHz
