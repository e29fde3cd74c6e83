schema_version: 1
extends: ../../../scenarios/workspace_right_legs.yaml
robot:
  rom:
    design:
      RF: {gamma: [-12.16 deg, -52.16 deg]}
