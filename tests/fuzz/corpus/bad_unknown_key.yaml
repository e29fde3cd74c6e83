# A typo in a workspace key.
schema_version: 1
extends: ../../../scenarios/workspace_right_legs.yaml
workspace:
  samples_per_jiont: 5
