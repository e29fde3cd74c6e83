schema_version: 1
extends: ../../../scenarios/workspace_right_legs.yaml
params:
  a: ${b}
  b: ${a}
workspace:
  samples_per_joint: ${a}
