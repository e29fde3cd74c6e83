# A unit power so large that the dimension's exponent would overflow (UBSan: signed overflow).
schema_version: 1
extends: ../../../scenarios/workspace_right_legs.yaml
workspace:
  grid_cell: 1 m^2147483647 * 1 m
