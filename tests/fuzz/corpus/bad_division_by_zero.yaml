schema_version: 1
extends: ../../../scenarios/workspace_right_legs.yaml
params:
  cells: 0
workspace:
  grid_cell: 1 in / ${cells}
