schema_version: 1
extends: ../../../scenarios/ik_validation.yaml
ik:
  method: newton
