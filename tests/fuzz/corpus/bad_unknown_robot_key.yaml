# A typo inside the robot description.
schema_version: 1
extends: ../../../scenarios/workspace_right_legs.yaml
robot:
  legs:
    front:
      femurr: 5 in
