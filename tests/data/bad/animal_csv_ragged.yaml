# The animal joint-angle CSV has a row with a missing cell.
schema_version: 1
extends: ../../../scenarios/supported_walking.yaml
output:
  animal_comparison: {rom: animal, animal_csv: csv/animal_ragged.csv}
