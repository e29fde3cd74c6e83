# A pressure line naming a muscle type the robot file does not define.
schema_version: 1
extends: ../../../scenarios/joint_step.yaml
robot:
  pneumatics:
    joints:
      front:
        cf:
          flexor:
            muscles:
              - {type: dmsp99, nominal_length: 5 in}
