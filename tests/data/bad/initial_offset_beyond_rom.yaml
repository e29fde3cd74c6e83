schema_version: 1
extends: ../../../scenarios/standing.yaml
walking:
  initial:
    # Robot V's front gamma stands at -32 deg; 0.5 rad outward is -3.4 deg, beyond -12.16 deg.
    offsets:
      gamma: 0.5 rad
