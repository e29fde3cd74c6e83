schema_version: 1
extends: ../../../scenarios/workspace_right_legs.yaml
output:
  figure_formats: [png, svgg]
