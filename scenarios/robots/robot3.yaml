# A Robot III-like hexapod for the seed's chapter 9 comparison: Robot V's legs with the coxa
# stretched out along the lateral axis (no pre-inclination) and wider ranges of motion.
#
# ASSUMPTION: the seed gives Robot III's geometry only as figures 88 and 90-93; we keep Robot V's
# link lengths and change what chapter 9 names as the difference, the coxa inclination. Its ROM
# set `wide` takes the cockroach's walking ranges (table 13, "animal") and widens each by 10 deg
# at both ends, with the front gamma 0..90 deg that section 9.4.3 gives for Robot III.
schema_version: 1
extends: robot5.yaml
name: Robot III-like
description: Robot V geometry with the coxa along the lateral axis (seed chapter 9) and wide ROM.
default_rom: wide
legs:
  front:
    coxa_inclination: 0 deg
rom:
  wide:
    RF: {gamma: [0 deg, 90 deg], beta: [-15 deg, 30 deg], alpha: [15 deg, 65 deg], cf: [20 deg, 80 deg], ft: [-25 deg, 55 deg]}
    LF: {gamma: [-90 deg, 0 deg], beta: [-15 deg, 30 deg], alpha: [-65 deg, -15 deg], cf: [-80 deg, -20 deg], ft: [-55 deg, 25 deg]}
    RM: {beta: [-15 deg, 30 deg], alpha: [27 deg, 57 deg], cf: [8 deg, 78 deg], ft: [0 deg, 50 deg]}
    LM: {beta: [-15 deg, 30 deg], alpha: [-57 deg, -27 deg], cf: [-78 deg, -8 deg], ft: [-50 deg, 0 deg]}
    RR: {beta: [-35 deg, 5 deg], cf: [-7 deg, 80 deg], ft: [-35 deg, 35 deg]}
    LR: {beta: [-35 deg, 5 deg], cf: [-80 deg, 7 deg], ft: [-35 deg, 35 deg]}
# Its front coxa I points along the lateral axis, so it takes its own generated mesh; every
# other segment is drawn with Robot V's (meshes/README.md).
meshes:
  legs:
    front:
      coxa_I: {file: ../../meshes/robot3/front_coxa_I.stl, unit: 1 mm, colour: [0.80, 0.52, 0.20]}
