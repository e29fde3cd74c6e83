schema_version: 1
name: small
task: workspace
backend: kinematic
seed: 7
params:
  l: 2 in
  half: ${l} / 2
  deg: {a: 30 deg}
workspace:
  legs: [RR]
  samples_per_joint: 3
  samples: {ft: 4}
  grid_cell: (${half} + 0.5 mm) * 2
  stance_slices:
    - {z: -8 in, y: -10 in, tolerance: 1 mm}
output: {figure_formats: [svg], signals: hdf5}
robot:
  name: tiny
  default_rom: r
  body: {length: 1 m, total_mass: 10 kg}
  legs:
    rear:
      attachment: {unit: in, values: [-13, -5, 0]}
      coxa_I_rotations: [{axis: z, angle: -35 deg}, {axis: y, joint: beta}]
      coxa_I: [-1.75 in, 0 in, 0 in]
      coxa_inclination: ${deg.a}
      gamma_zero: coxa
      coxa_II_rotations: [{axis: z, angle: 35 deg}]
      coxa_II: [-5.5 in, 0 in, 0 in]
      femur: 7.74 in
      tibia: 9.875 in
      table_lengths: ~
      segments:
        coxa: {mass: 1 lb, inertia: {xx: 1 lb*in^2, yy: 2 g*mm^2, zz: 3 kg*m^2}, note: "x"}
  rom:
    r:
      RR: {beta: [-20 deg, 5 deg], cf: [0 deg, 40 deg], ft: [-0.5 rad, 0.5 rad]}
