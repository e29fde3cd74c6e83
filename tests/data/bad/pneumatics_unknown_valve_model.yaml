# A misspelt valve model.
schema_version: 1
extends: ../../../scenarios/joint_step.yaml
pneumatics:
  valve_model: switchng
