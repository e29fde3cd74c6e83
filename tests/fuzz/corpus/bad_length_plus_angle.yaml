schema_version: 1
extends: ../../../scenarios/workspace_right_legs.yaml
params:
  tilt: 30 deg
robot:
  legs:
    front:
      coxa_inclination: ${tilt} + 2 in
