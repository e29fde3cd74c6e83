# The animal comparison names a ROM set the robot file does not have.
schema_version: 1
extends: ../../../scenarios/supported_walking.yaml
output:
  animal_comparison:
    rom: animl
