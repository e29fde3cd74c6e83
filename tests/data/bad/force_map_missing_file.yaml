# The force map CSV is not there.
schema_version: 1
extends: ../../../scenarios/muscle_force_map.yaml
muscle_force_map:
  data: csv/no_such_force_map.csv
