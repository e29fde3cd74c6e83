schema_version: 1
extends: ../../../scenarios/ik_reachable_grids.yaml
ik_grid:
  boxes:
    front: {x: [10 in, -2 in], y: [-16 in, -4 in], z: [-12 in, -3 in]}
