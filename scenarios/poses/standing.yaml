# Robot V standing: all six feet about 8 in below the BC joints (the seed's z = -8 in stance
# plane), every angle inside the design ROM. Given per leg type; the left legs are the mirror
# image by the sign rule. Feet (BC frame, right legs): front (6.0, -12.1, -7.9) in,
# middle (-4.2, -14.5, -8.0) in, rear (-12.4, -9.1, -7.9) in.
schema_version: 1
name: standing
description: all six feet on the ground, body about 8 in up
legs:
  front: {gamma: -32 deg, beta: -40 deg, alpha: 50 deg, cf: 5 deg, ft: 30 deg}
  middle: {beta: -40 deg, alpha: 40 deg, cf: 5 deg, ft: 40 deg}
  rear: {beta: -10 deg, cf: 10 deg, ft: 0 deg}
