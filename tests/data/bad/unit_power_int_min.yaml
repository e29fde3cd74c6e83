# The most negative int as a unit power (UBSan: negation overflow when the unit is printed).
schema_version: 1
extends: ../../../scenarios/workspace_right_legs.yaml
workspace:
  grid_cell: 2 m^-2147483648
