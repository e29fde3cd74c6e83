# The step goes nowhere: to equals from.
schema_version: 1
extends: ../../../scenarios/pressure_step.yaml
pressure_step:
  to: 150 kPa
