# The animal joint-angle CSV does not exist.
schema_version: 1
extends: ../../../scenarios/supported_walking.yaml
output:
  animal_comparison:
    animal_csv: csv/no_such_animal.csv
