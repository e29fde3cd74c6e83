# The cockroach model (robots/cockroach.yaml) standing: all six feet 7.0 in below the BC joints
# (the animal stands lower than Robot V, seed chapter 9), every angle inside table 13's animal
# ROM with the gamma joints at the middle of theirs (front -72.5 deg, middle and rear -35 deg:
# room for the gamma rotation test's +-0.4 rad). Found by a grid search over the other joints for
# the largest distance to their ROM ends at that height. Feet (BC frame, right legs): front
# (-8.87, -7.16, -7.00) in, middle (-1.90, -12.37, -7.00) in, rear (-15.57, -6.94, -7.00) in.
schema_version: 1
name: cockroach_standing
description: the cockroach model on all six feet, body 7 in up, gamma at the middle of its ROM
legs:
  front: {gamma: -72.5 deg, beta: 11.2 deg, alpha: 44.5 deg, cf: 42.3 deg, ft: 21 deg}
  middle: {gamma: -35 deg, beta: 6.2 deg, alpha: 42 deg, cf: 45.5 deg, ft: 26.5 deg}
  rear: {gamma: -35 deg, beta: -22 deg, alpha: 14 deg, cf: 19.7 deg, ft: 17.5 deg}
