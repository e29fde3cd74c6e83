schema_version: 1
extends: ../../../scenarios/standing.yaml
walking:
  initial:
    offsets: {gama: 0.2 rad}
