# A typo inside a muscle type of the robot's pneumatics.
schema_version: 1
extends: ../../../scenarios/joint_step.yaml
robot:
  pneumatics:
    muscle_types:
      dmsp20:
        alpha00: 20 deg
