schema_version: 1
extends: ../../../scenarios/workspace_right_legs.yaml
workspace:
  legs: [RF, RM
  samples_per_joint: 5
