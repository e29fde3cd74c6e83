# The joint to step does not exist.
schema_version: 1
extends: ../../../scenarios/joint_step.yaml
joint_step:
  joint: RF.cff
