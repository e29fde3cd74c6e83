schema_version: 1
extends: ../../../scenarios/workspace_right_legs.yaml
workspace:
  samples:
    ft: 1
