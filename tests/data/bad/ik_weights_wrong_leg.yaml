schema_version: 1
extends: ../../../scenarios/ik_validation.yaml
ik:
  weights:
    front: ../../../scenarios/ik/robot5_rear.json
