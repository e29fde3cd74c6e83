# A cockroach model for the seed's gamma rotation test (9.5.3, figures 108-109): every leg with
# the animal's five joints, gamma, beta, alpha, CF and FT (seed 9.1-9.2: the digitised Blaberus
# discoidalis reduced to 5 DOF per leg, front, middle and rear; the simulated cockroach had all
# five in every leg).
#
# ASSUMPTION: Robot III's geometry at Robot V's scale. The seed gives no segment lengths of the
# animal or of Robot III (only figures 88 and 90-93), and we cite no published Blaberus
# morphology here. Robot III differs from Robot V in the coxa (9.4): it is stretched out along
# the lateral axis at zero, and gamma, beta and alpha meet at the BC joint (figure 88b). So every
# leg keeps Robot V's link lengths (tables 1, 3, 5; same body) and:
#   - coxa I points along the lateral axis at gamma = 0 (coxa_inclination 0 deg), as robot3.yaml's
#     front leg;
#   - the middle and rear legs' fixed gamma rotation of -35 deg (appendix forward_rm/forward_rr)
#     becomes the gamma joint;
#   - the rear leg's fixed 35 deg / -30 deg intermediate link (equation 6) becomes the alpha
#     joint about coxa II's x axis; its coxa II keeps its 5.5 in length along x.
# Angles are in Robot V's engine convention (gamma from the lateral axis), so table 13's "animal"
# column applies as printed.
schema_version: 1
extends: robot5.yaml
name: Cockroach model
description: >-
  Five joints on every leg (gamma, beta, alpha, CF, FT) as in the seed's simulated cockroach;
  Robot III's outstretched coxa at Robot V's scale (an assumption); table 13's animal ROM.
default_rom: animal

legs:
  front:
    coxa_inclination: 0 deg
  middle:
    coxa_I_rotations:
      - {axis: z, joint: gamma}
      - {axis: y, joint: beta}
    coxa_inclination: 0 deg
    gamma_zero: lateral_axis
    segments:
      # ASSUMPTION: the new gamma link is Robot V's front gamma link (table 8), the same part.
      gamma: {joint: gamma, mass: 2.27220e-1 lb, inertia: {xx: 6.227630e-1 lb*in^2, yy: 7.774512e-2 lb*in^2, zz: 5.538451e-1 lb*in^2, yz: 5.532458e-2 lb*in^2},
              note: "assumed: Robot V's front gamma link (table 8)"}
  rear:
    coxa_I_rotations:
      - {axis: z, joint: gamma}
      - {axis: y, joint: beta}
    coxa_inclination: 0 deg
    gamma_zero: lateral_axis
    coxa_II_rotations:
      - {axis: x, joint: alpha}
    segments:
      # ASSUMPTION: the rear leg's new gamma and beta links are Robot V's front ones (table 8);
      # Robot V's rear coxa (on beta there) is coxa II here and turns with alpha.
      gamma: {joint: gamma, mass: 2.27220e-1 lb, inertia: {xx: 6.227630e-1 lb*in^2, yy: 7.774512e-2 lb*in^2, zz: 5.538451e-1 lb*in^2, yz: 5.532458e-2 lb*in^2},
              note: "assumed: Robot V's front gamma link (table 8)"}
      beta: {joint: beta, mass: 4.4052402e-1 lb, inertia: {xx: 2.618703 lb*in^2, yy: 1.651737 lb*in^2, zz: 1.196265 lb*in^2, yz: 6.267821e-2 lb*in^2},
             note: "assumed: Robot V's front beta link (table 8)"}
      coxa: {joint: alpha}

# Robot V's meshes fit Robot V's segments only: every segment is drawn from this file's geometry.
meshes: null
# Table 11 calibrates Robot V's potentiometers; the model has no sensor table.
sensors: null

# One ROM set, `animal` (table 13's "animal walking" column, Blaberus discoidalis in Robot V's
# convention) where the table has the joint. ASSUMPTIONS where it has none: the middle and rear
# gamma within 25 deg of Robot V's fixed -35 deg (-60..-10 deg; room for the gamma test's
# +-0.4 rad), the rear alpha -20..20 deg about coxa II's axis. Robot V's other sets do not fit
# these legs and are removed.
rom:
  design: null
  desired: null
  initial_measured: null
  before_tuning: null
  final: null
  tuned: null
  animal:
    RM: {gamma: [-60 deg, -10 deg]}
    LM: {gamma: [10 deg, 60 deg]}
    RR: {gamma: [-60 deg, -10 deg], alpha: [-20 deg, 20 deg]}
    LR: {gamma: [10 deg, 60 deg], alpha: [-20 deg, 20 deg]}

# ASSUMPTION: the new joints have the same muscles as the corresponding front joints (middle and
# rear gamma as the front gamma; the rear alpha, below, as the front beta). Every lever is perpendicular at
# the middle of the animal ROM (Robot V's are at the middle of its design ROM): the same rule.
pneumatics:
  joints:
    front:
      gamma: {reference_angle: -72.5 deg}
      beta: {reference_angle: 7.5 deg}
      alpha: {reference_angle: 40 deg}
      cf: {reference_angle: 50 deg}
      ft: {reference_angle: 15 deg}
    middle:
      gamma: {moment_arm: 0.6 in, reference_angle: -35 deg, efficiency: 1.0,
        flexor: {muscles: [{type: dmsp20, nominal_length: 4 in, contraction_at_reference: 11%}]},
        extensor: {muscles: [{type: dmsp20, nominal_length: 4 in, contraction_at_reference: 11%}]}}
      beta: {reference_angle: 7.5 deg}
      alpha: {reference_angle: 42 deg}
      cf: {reference_angle: 43 deg}
      ft: {reference_angle: 25 deg}
    rear:
      gamma: {moment_arm: 0.6 in, reference_angle: -35 deg, efficiency: 1.0,
        flexor: {muscles: [{type: dmsp20, nominal_length: 4 in, contraction_at_reference: 11%}]},
        extensor: {muscles: [{type: dmsp20, nominal_length: 4 in, contraction_at_reference: 11%}]}}
      beta: {reference_angle: -15 deg}
      # Not the front alpha's 0.6 in lever: standing needs 10.0 N m of the rear alpha (the centre
      # of mass is over the rear legs), 121 % of what that pair gives. The front beta's pair
      # (1 in, 6.5 in muscles) instead.
      alpha: {moment_arm: 1 in, reference_angle: 0 deg, efficiency: 1.0,
        flexor: {muscles: [{type: dmsp20, nominal_length: 6.5 in, contraction_at_reference: 11%}]},
        extensor: {muscles: [{type: dmsp20, nominal_length: 6.5 in, contraction_at_reference: 11%}]}}
      cf: {reference_angle: 36.5 deg}
      ft: {reference_angle: 0 deg}
