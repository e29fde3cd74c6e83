# The force map CSV has the wrong header.
schema_version: 1
extends: ../../../scenarios/muscle_force_map.yaml
muscle_force_map:
  data: csv/bad_header.csv
