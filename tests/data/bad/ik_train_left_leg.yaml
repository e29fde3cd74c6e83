schema_version: 1
extends: ../../../scenarios/ik_train_front.yaml
ik_train:
  leg: LF
