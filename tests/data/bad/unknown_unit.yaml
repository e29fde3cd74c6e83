schema_version: 1
extends: ../../../scenarios/workspace_right_legs.yaml
workspace:
  grid_cell: 0.25 inch
