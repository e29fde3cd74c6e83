# The animal joint-angle CSV names a joint the robot does not have.
schema_version: 1
extends: ../../../scenarios/supported_walking.yaml
output:
  animal_comparison: {rom: animal, animal_csv: csv/animal_unknown_joint.csv}
