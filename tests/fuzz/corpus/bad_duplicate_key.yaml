schema_version: 1
extends: ../../../scenarios/workspace_right_legs.yaml
workspace:
  samples_per_joint: 5
  grid_cell: 0.5 in
  samples_per_joint: 7
