# The force map CSV has text where a number belongs.
schema_version: 1
extends: ../../../scenarios/muscle_force_map.yaml
muscle_force_map:
  data: csv/bad_number.csv
