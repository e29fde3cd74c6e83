schema_version: 1
extends: ../../../scenarios/ik_validation.yaml
ik:
  weights:
    rear: weights/truncated.json
