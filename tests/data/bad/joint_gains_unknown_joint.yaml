# Per-joint gains for a joint the robot lacks.
schema_version: 1
extends: ../../../scenarios/joint_step.yaml
joint_control:
  joint_gains:
    RM.gamma: {kp: 2 rad^-1}
