# The line to step does not exist.
schema_version: 1
extends: ../../../scenarios/pressure_step.yaml
pressure_step:
  line: RF.cf.flexer
