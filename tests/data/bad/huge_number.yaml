schema_version: 1
extends: ../../../scenarios/workspace_right_legs.yaml
robot:
  legs:
    front:
      coxa_inclination: 1e400 deg
