schema_version: 1
extends: ../../../scenarios/workspace_right_legs.yaml
workspace:
  grid_cell: (1 in + 2 in
