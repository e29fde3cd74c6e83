# The force map CSV has a negative force (a muscle only pulls).
schema_version: 1
extends: ../../../scenarios/muscle_force_map.yaml
muscle_force_map:
  data: csv/negative_force.csv
