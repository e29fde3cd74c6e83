# Reachable-point grids (seed section 3.2.2, figures 21-24): the seed's middle and rear boxes;
# the front box is moved to cover the front validation path (the seed reuses the middle box).
#   blaberus run scenarios/ik_reachable_grids.yaml
schema_version: 1
name: ik_reachable_grids
description: MMP solutions on Cartesian grids of foot targets, with a status per target.
task: ik_grid
robot: robots/robot5.yaml
ik_grid:
  legs: [RF, RM, RR]
  boxes:
    front: {x: [-2 in, 10 in], y: [-16 in, -4 in], z: [-12 in, -3 in], spacing: 0.5 in}
    middle: {x: [-12 in, 2 in], y: [-16 in, -4 in], z: [-12 in, -6 in], spacing: 0.5 in}
    rear: {x: [-15 in, -4 in], y: [-13 in, -4 in], z: [-10 in, -4 in], spacing: 0.5 in}
