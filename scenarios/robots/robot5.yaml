# Robot V, the 24-joint pneumatic hexapod of the seed document (Kingsley's design).
#
# Frames: body x forward, y to the left, z up (the seed's inertial frame). Each leg's BC-joint
# frame is aligned with the body axes. Every leg type is written for its right-side leg; the left
# legs are its mirror image, and their angles follow the seed's sign rule (gamma, alpha, CF and FT
# negated, beta not).
#
# Angles are in the engine convention, the seed's chapter 8 one (figure 81, tables 10-13):
# gamma from the lateral axis, CF from the line perpendicular to coxa II, FT from the line
# perpendicular to the femur. The appendix code's own angles differ by fixed offsets:
#   appendix gamma = gamma + coxa_inclination (front legs; gamma_zero: lateral_axis below)
#   appendix forward_rf() input ("Yobotics") cf = cf + atan2(4.045, 3), ft = ft - 90 deg
# `blaberus fk --convention appendix|yobotics|cockroach` converts at the edge.
#
# Geometry: link vectors exactly as the appendix's forward_rf/forward_rm/forward_rr; femur and
# tibia lengths of tables 1, 3, 5. The compile step checks |l1|..|l4| against `table_lengths`.
schema_version: 1
name: Robot V
description: >-
  Robot V (seed chapters 3, 5 and 8). Link vectors from the appendix forward kinematics, ranges of
  motion from tables 2, 4, 6, 10, 12 and 13, masses and inertias from table 8.
body:
  length: 40 in
  total_mass: 33 lb
  # ASSUMPTION (dynamics): the body is a box of length x width x height for its inertia and its
  # collisions; its mass is total_mass minus the legs (table 8 gives no body row): 22 lb, 10.0 kg.
  width: 10 in
  height: 3 in
  # The body's centre of mass, set so that the WHOLE robot's centre of mass in the standing pose
  # (poses/standing.yaml) is where the seed puts it: over the rear legs' BC joints (chapter 1: the
  # valves sit at the rear "to place the center of mass of the robot above the body-coxa joint of
  # the rear legs") and 3.6875 in above the BC joints' plane (3.5.1: stance feet 12.5 in, front BC
  # joint 3.6875 in below it). ASSUMPTION: the seed gives the robot's centre, not the body's; this
  # one follows from it and table 8's legs (their centre lies below and ahead of the rear BC
  # joints), and sits above the box: the valve manifolds, supply lines and electronics on top.
  # A run's dynamics.json gives the robot's centre at the start pose (robot_com_at_start_pose_in).
  com: [-18.48 in, 0 in, 7.11 in]

# ASSUMPTION (dynamics): table 8 gives no centres of mass. Every segment's centre of mass is at
# the middle of the segment, halfway between its joint and the next joint (the foot for the
# tibia); give `com: [x, y, z]` in the segment's frame to override. Each segment names the joint
# it turns with (`joint:`): that is its rigid body in the Bullet model. Segments without an
# inertia tensor are uniform rods of radius 0.375 in along the segment. A run's dynamics.json
# lists every link's mass, centre of mass and principal inertia as the engine uses them.
default_rom: design

legs:
  front:
    # ASSUMPTION: the seed gives no BC-joint positions on the body. We place the front, middle and
    # rear BC joints at x = +13, 0, -13 in (a 40 in body) and 5 in either side of the centre line.
    attachment: [13 in, -5 in, 0 in]
    coxa_I_rotations:
      - {axis: z, joint: gamma}
      - {axis: y, joint: beta}
    coxa_I: [-2.37 in, -3.769 in, 0 in]
    # The coxa pre-inclination, atan2(2.37, 3.769) = 32.16 deg (seed section 9.4.1). A variant
    # file (or --set robot.legs.front.coxa_inclination=0deg) turns coxa I to the lateral axis.
    coxa_inclination: 32.16226 deg
    gamma_zero: lateral_axis
    coxa_II_rotations:
      - {axis: x, joint: alpha}
    coxa_II: [-3 in, -4.045 in, 0 in]
    femur: 5.864 in
    tibia: 5.80 in
    table_lengths: [4.452 in, 5.036 in, 5.864 in, 5.80 in]   # table 1
    segments:   # table 8 (lb and lb*in^2); the tibia's inertia is missing in the seed
      gamma: {joint: gamma, mass: 2.27220e-1 lb, inertia: {xx: 6.227630e-1 lb*in^2, yy: 7.774512e-2 lb*in^2, zz: 5.538451e-1 lb*in^2, yz: 5.532458e-2 lb*in^2}}
      beta: {joint: beta, mass: 4.4052402e-1 lb, inertia: {xx: 2.618703 lb*in^2, yy: 1.651737 lb*in^2, zz: 1.196265 lb*in^2, yz: 6.267821e-2 lb*in^2}}
      coxa: {joint: alpha, mass: 5.5715623e-1 lb, inertia: {xx: 1.860429 lb*in^2, yy: 2.098623 lb*in^2, zz: 1.463382 lb*in^2, xy: 1.724261e-2 lb*in^2, xz: -6.916335e-1 lb*in^2, yz: -4.333645e-2 lb*in^2}}
      femur: {joint: cf, mass: 4.4036821e-1 lb, inertia: {xx: 2.954373 lb*in^2, yy: 2.998603 lb*in^2, zz: 4.371915e-1 lb*in^2, yz: -3.015959e-1 lb*in^2}}
      tibia: {joint: ft, mass: 2.2963843e-1 lb, note: "table 8 prints no inertia for the front tibia"}

  middle:
    attachment: [0 in, -5 in, 0 in]
    coxa_I_rotations:
      - {axis: z, angle: -35 deg}     # gamma fixed at -35 deg (appendix forward_rm)
      - {axis: y, joint: beta}
    coxa_I: [-2.55 in, -3.275 in, 0 in]
    coxa_II_rotations:
      - {axis: x, joint: alpha}
    # The appendix writes l2 = (-3.33, -2.774) but its CF offset as atan2(2.744, 3.33); table 3's
    # 4.334 in matches 2.774, so the engine uses 2.774 (a 0.3 deg difference in the yobotics CF).
    coxa_II: [-3.33 in, -2.774 in, 0 in]
    femur: 7.16 in
    tibia: 6.625 in
    table_lengths: [4.15 in, 4.334 in, 7.16 in, 6.625 in]   # table 3
    segments:   # table 8; the middle tibia's inertia is garbled in the seed and left out
      beta: {joint: beta, mass: 4.9607907e-1 lb, inertia: {xx: 3.369076 lb*in^2, yy: 1.837608 lb*in^2, zz: 1.762069 lb*in^2, yz: 1.963261e-1 lb*in^2}}
      coxa: {joint: alpha, mass: 7.0766341e-1 lb, inertia: {xx: 4.173249 lb*in^2, yy: 3.752697 lb*in^2, zz: 2.53096 lb*in^2, xy: 3.527953e-2 lb*in^2, xz: -1.272201 lb*in^2, yz: -3.673386e-2 lb*in^2}}
      femur: {joint: cf, mass: 5.7020337e-1 lb, inertia: {xx: 4.880589 lb*in^2, yy: 5.123895 lb*in^2, zz: 7.741752e-1 lb*in^2, xy: -2.310586e-4 lb*in^2, xz: -3.501823e-3 lb*in^2, yz: -4.125603e-1 lb*in^2}}
      tibia: {joint: ft, mass: 2.5642978e-1 lb, note: "table 8's inertia for the middle tibia is unreadable"}

  rear:
    attachment: [-13 in, -5 in, 0 in]
    coxa_I_rotations:
      - {axis: z, angle: -35 deg}     # gamma fixed at -35 deg (appendix forward_rr)
      - {axis: y, joint: beta}
    coxa_I: [-1.75 in, 0 in, 0 in]
    coxa_II_rotations:                # the fixed 35 deg / -30 deg intermediate link (equation 6)
      - {axis: z, angle: 35 deg}
      - {axis: y, angle: -30 deg}
    coxa_II: [-5.5 in, 0 in, 0 in]
    femur: 7.74 in
    tibia: 9.875 in
    table_lengths: [1.75 in, 5.5 in, 7.74 in, 9.875 in]   # table 5
    segments:   # table 8 (its third rear row is labelled "Femur" again; it is the tibia)
      coxa: {joint: beta, mass: 7.0427385e-1 lb, inertia: {xx: 2.026711 lb*in^2, yy: 5.259318 lb*in^2, zz: 5.742432 lb*in^2, xy: 1.184812e-1 lb*in^2, xz: 1.752532e-1 lb*in^2, yz: -2.973040e-2 lb*in^2}}
      # Table 8's rear femur prints Ixx, Izz, Ixy, Iyz and (twice, differently) Ixz, but no Iyy.
      # ASSUMPTION: Iyy = 1.05 Ixx, the middle femur's ratio (5.124 / 4.881); Ixz the first printing.
      femur: {joint: cf, mass: 5.7845330e-1 lb, inertia: {xx: 5.734787 lb*in^2, yy: 6.021526 lb*in^2, zz: 7.842661e-1 lb*in^2, xy: -2.458232e-4 lb*in^2, xz: -2.823871e-3 lb*in^2, yz: -4.468933e-1 lb*in^2},
              note: "table 8; Iyy assumed (1.05 Ixx, as the middle femur)"}
      tibia: {joint: ft, mass: 2.7244938e-1 lb, inertia: {xx: 4.877462 lb*in^2, yy: 6.465154e-2 lb*in^2, zz: 4.877484 lb*in^2, xy: 8.794328e-2 lb*in^2, xz: 2.341940e-5 lb*in^2, yz: -1.361265e-3 lb*in^2}}

# Meshes drawing each segment (renderer, URDF export): the parametric meshes that
# `blaberus meshes generate` builds from this file's geometry, committed under meshes/robot5/
# (binary STL in millimetres; frames in meshes/README.md). A CAD export replaces a file here,
# with `offset` placing it in the segment frame and `unit` giving its length unit.
meshes:
  body: {file: ../../meshes/robot5/body.stl, unit: 1 mm, colour: [0.35, 0.37, 0.42]}
  legs:
    front:
      gamma_link: {file: ../../meshes/robot5/front_gamma_link.stl, unit: 1 mm, colour: [0.30, 0.32, 0.36]}
      coxa_I: {file: ../../meshes/robot5/front_coxa_I.stl, unit: 1 mm, colour: [0.80, 0.52, 0.20]}
      coxa_II: {file: ../../meshes/robot5/front_coxa_II.stl, unit: 1 mm, colour: [0.85, 0.62, 0.25]}
      femur: {file: ../../meshes/robot5/front_femur.stl, unit: 1 mm, colour: [0.25, 0.50, 0.78]}
      tibia: {file: ../../meshes/robot5/front_tibia.stl, unit: 1 mm, colour: [0.35, 0.65, 0.40]}
      foot: {file: ../../meshes/robot5/front_foot.stl, unit: 1 mm, colour: [0.15, 0.15, 0.15]}
    middle:
      coxa_I: {file: ../../meshes/robot5/middle_coxa_I.stl, unit: 1 mm, colour: [0.80, 0.52, 0.20]}
      coxa_II: {file: ../../meshes/robot5/middle_coxa_II.stl, unit: 1 mm, colour: [0.85, 0.62, 0.25]}
      femur: {file: ../../meshes/robot5/middle_femur.stl, unit: 1 mm, colour: [0.25, 0.50, 0.78]}
      tibia: {file: ../../meshes/robot5/middle_tibia.stl, unit: 1 mm, colour: [0.35, 0.65, 0.40]}
      foot: {file: ../../meshes/robot5/middle_foot.stl, unit: 1 mm, colour: [0.15, 0.15, 0.15]}
    rear:
      coxa_I: {file: ../../meshes/robot5/rear_coxa_I.stl, unit: 1 mm, colour: [0.80, 0.52, 0.20]}
      coxa_II: {file: ../../meshes/robot5/rear_coxa_II.stl, unit: 1 mm, colour: [0.85, 0.62, 0.25]}
      femur: {file: ../../meshes/robot5/rear_femur.stl, unit: 1 mm, colour: [0.25, 0.50, 0.78]}
      tibia: {file: ../../meshes/robot5/rear_tibia.stl, unit: 1 mm, colour: [0.35, 0.65, 0.40]}
      foot: {file: ../../meshes/robot5/rear_foot.stl, unit: 1 mm, colour: [0.15, 0.15, 0.15]}

# Ranges of motion, [min, max] per joint, engine convention, each leg in its own signs (left legs
# mirrored). Sets:
#   design            tables 2, 4, 6 (chapter 3, joints pushed to their mechanical stops; used for
#                     the workspace and the IK training grids). Table 2's gamma -20..20 deg is in
#                     appendix angles: -52.16..-12.16 deg here.
#   desired           table 10 "desired ROM" (the design criteria)
#   initial_measured  table 10 "initial measured ROM"
#   before_tuning     table 10 "final ROM before tuning", left and right. The rear rows of the
#                     table's right column are shifted up one line by the text extraction; we read
#                     them as BE -43..-21, CF -5..38, FT -36..40.
#   final             table 12 "final actual ROM" after sensor tuning, left and right
#   tuned             table 13 "tuned ROM" (one column; the left legs are its mirror)
#   animal            table 13 "animal walking" (Blaberus discoidalis, in Robot V's convention)
rom:
  design:
    RF: {gamma: [-52.16 deg, -12.16 deg], beta: [-70 deg, 0 deg], alpha: [45 deg, 65 deg], cf: [0 deg, 50 deg], ft: [-30 deg, 30 deg]}
    LF: {gamma: [12.16 deg, 52.16 deg], beta: [-70 deg, 0 deg], alpha: [-65 deg, -45 deg], cf: [-50 deg, 0 deg], ft: [-30 deg, 30 deg]}
    RM: {beta: [-50 deg, -10 deg], alpha: [30 deg, 60 deg], cf: [0 deg, 30 deg], ft: [-40 deg, 40 deg]}
    LM: {beta: [-50 deg, -10 deg], alpha: [-60 deg, -30 deg], cf: [-30 deg, 0 deg], ft: [-40 deg, 40 deg]}
    RR: {beta: [-20 deg, 5 deg], cf: [0 deg, 40 deg], ft: [-40 deg, 40 deg]}
    LR: {beta: [-20 deg, 5 deg], cf: [-40 deg, 0 deg], ft: [-40 deg, 40 deg]}
  desired:
    RF: {gamma: [-52.16 deg, -12.16 deg], beta: [-80 deg, -50 deg], alpha: [20 deg, 60 deg], cf: [-20 deg, 30 deg], ft: [-30 deg, 45 deg]}
    LF: {gamma: [12.16 deg, 52.16 deg], beta: [-80 deg, -50 deg], alpha: [-60 deg, -20 deg], cf: [-30 deg, 20 deg], ft: [-45 deg, 30 deg]}
    RM: {beta: [-80 deg, -50 deg], alpha: [20 deg, 60 deg], cf: [-10 deg, 40 deg], ft: [-30 deg, 45 deg]}
    LM: {beta: [-80 deg, -50 deg], alpha: [-60 deg, -20 deg], cf: [-40 deg, 10 deg], ft: [-45 deg, 30 deg]}
    RR: {beta: [-40 deg, 0 deg], cf: [-10 deg, 40 deg], ft: [-30 deg, 45 deg]}
    LR: {beta: [-40 deg, 0 deg], cf: [-40 deg, 10 deg], ft: [-45 deg, 30 deg]}
  initial_measured:
    RF: {gamma: [-69.16 deg, -8.16 deg], beta: [-73 deg, -32 deg], alpha: [12 deg, 50 deg], cf: [-21 deg, 20 deg], ft: [-28 deg, 43 deg]}
    LF: {gamma: [8.16 deg, 69.16 deg], beta: [-73 deg, -32 deg], alpha: [-50 deg, -12 deg], cf: [-20 deg, 21 deg], ft: [-43 deg, 28 deg]}
    RM: {beta: [-88 deg, -40 deg], alpha: [27 deg, 42 deg], cf: [3 deg, 41 deg], ft: [-23 deg, 46 deg]}
    LM: {beta: [-88 deg, -40 deg], alpha: [-42 deg, -27 deg], cf: [-41 deg, -3 deg], ft: [-46 deg, 23 deg]}
    RR: {beta: [-46 deg, -25 deg], cf: [-8 deg, 39 deg], ft: [-37 deg, 54 deg]}
    LR: {beta: [-46 deg, -25 deg], cf: [-39 deg, 8 deg], ft: [-54 deg, 37 deg]}
  before_tuning:
    RF: {gamma: [-35.16 deg, -6.16 deg], beta: [-74 deg, -36 deg], alpha: [18 deg, 40 deg], cf: [-22 deg, 48 deg], ft: [-15 deg, 48 deg]}
    LF: {gamma: [18.16 deg, 42.16 deg], beta: [-82 deg, -43 deg], alpha: [-49 deg, -13 deg], cf: [-28 deg, 20 deg], ft: [-34 deg, 40 deg]}
    RM: {beta: [-76 deg, -23 deg], alpha: [27 deg, 37 deg], cf: [5 deg, 41 deg], ft: [-40 deg, 55 deg]}
    LM: {beta: [-80 deg, -40 deg], alpha: [-35 deg, -23 deg], cf: [-40 deg, 0 deg], ft: [-50 deg, 14 deg]}
    RR: {beta: [-43 deg, -21 deg], cf: [-5 deg, 38 deg], ft: [-36 deg, 40 deg]}
    LR: {beta: [-46 deg, -11 deg], cf: [-29 deg, 22 deg], ft: [-37 deg, 38 deg]}
  final:
    RF: {gamma: [-52.16 deg, -12.16 deg], beta: [-75 deg, -35 deg], alpha: [20 deg, 45 deg], cf: [-20 deg, 30 deg], ft: [-30 deg, 50 deg]}
    LF: {gamma: [12.16 deg, 52.16 deg], beta: [-75 deg, -35 deg], alpha: [-45 deg, -20 deg], cf: [-25 deg, 25 deg], ft: [-40 deg, 35 deg]}
    RM: {beta: [-76 deg, -30 deg], alpha: [27 deg, 37 deg], cf: [5 deg, 40 deg], ft: [-50 deg, 50 deg]}
    LM: {beta: [-80 deg, -40 deg], alpha: [-35 deg, -23 deg], cf: [-45 deg, 0 deg], ft: [-45 deg, 40 deg]}
    RR: {beta: [-43 deg, -21 deg], cf: [-8 deg, 34 deg], ft: [-35 deg, 40 deg]}
    LR: {beta: [-50 deg, -25 deg], cf: [-30 deg, 20 deg], ft: [-35 deg, 40 deg]}
  tuned:
    RF: {gamma: [-52.16 deg, -12.16 deg], beta: [-75 deg, -35 deg], alpha: [20 deg, 45 deg], cf: [-20 deg, 25 deg], ft: [-30 deg, 35 deg]}
    LF: {gamma: [12.16 deg, 52.16 deg], beta: [-75 deg, -35 deg], alpha: [-45 deg, -20 deg], cf: [-25 deg, 20 deg], ft: [-35 deg, 30 deg]}
    RM: {beta: [-76 deg, -40 deg], alpha: [27 deg, 35 deg], cf: [5 deg, 40 deg], ft: [-40 deg, 45 deg]}
    LM: {beta: [-76 deg, -40 deg], alpha: [-35 deg, -27 deg], cf: [-40 deg, -5 deg], ft: [-45 deg, 40 deg]}
    RR: {beta: [-43 deg, -25 deg], cf: [-8 deg, 30 deg], ft: [-35 deg, 35 deg]}
    LR: {beta: [-43 deg, -25 deg], cf: [-30 deg, 8 deg], ft: [-35 deg, 35 deg]}
  animal:
    RF: {gamma: [-100 deg, -45 deg], beta: [-5 deg, 20 deg], alpha: [25 deg, 55 deg], cf: [30 deg, 70 deg], ft: [-15 deg, 45 deg]}
    LF: {gamma: [45 deg, 100 deg], beta: [-5 deg, 20 deg], alpha: [-55 deg, -25 deg], cf: [-70 deg, -30 deg], ft: [-45 deg, 15 deg]}
    RM: {beta: [-5 deg, 20 deg], alpha: [37 deg, 47 deg], cf: [18 deg, 68 deg], ft: [10 deg, 40 deg]}
    LM: {beta: [-5 deg, 20 deg], alpha: [-47 deg, -37 deg], cf: [-68 deg, -18 deg], ft: [-40 deg, -10 deg]}
    RR: {beta: [-25 deg, -5 deg], cf: [3 deg, 70 deg], ft: [-25 deg, 25 deg]}
    LR: {beta: [-25 deg, -5 deg], cf: [-70 deg, -3 deg], ft: [-25 deg, 25 deg]}

# Pneumatic actuation (seed chapter 5.2-5.4, section 8.1.2). Pressures: `_gauge` keys are above
# ambient, `_absolute` keys absolute; the engine works in absolute pressure inside.
#
# Muscles: Festo DMSP-20 tubes (the seed's figure 42 muscle). Their force parameters a, b (eq. 40)
# and the Sarosi coefficients come from `blaberus pneumatics fit` on the DMSP-20 measurements of
# Martens and Boblan (2017), scenarios/data/festo_dmsp20_force_map.csv; the fit's errors are in
# the README. r0 is the tube's 10 mm inner radius.
# ASSUMPTION: the seed gives no muscle lengths, moment arms or lever angles for Robot V. Below,
# every joint has one lever of radius r perpendicular to its muscles at the middle of the design
# ROM (reference_angle), muscles at 11 % contraction there, and lengths chosen so the design ROM
# stays inside the stroke. The flexor turns each joint to larger engine angles.
# ASSUMPTION: section 8.1.2 says some joints have two flexors or extensors on one pressure line
# without naming them; here the CF joints of the middle and rear legs (which carry the body in
# stance) have two extensors on their extensor line.
pneumatics:
  muscle_types:
    dmsp20:
      r0: 10 mm
      alpha0: 22 deg       # ASSUMPTION: braid angle at rest; only defaults a, b (given below, so unused here): the volume follows the force law
      # `blaberus pneumatics fit` (in-sample / leave-one-pressure-out RMSE: Tondu-Lopez 94.1 / 106.2 N,
      # Sarosi 6.3 / 6.5 N over the 36 measured points)
      a: 18.6854
      b: 11.0379
      sarosi: {a: 0.000100136 m^2, b: 415.29 N, c: -54.2469, d: -0.00872462 m^2, e: 0.00268083 m^2, f: -310.834 N, min_contraction: 0.0133333}
      max_contraction: 25%   # Festo data sheet; the seed's figure 42 stops at 20 %
      max_stretch: 3%        # the seed; Festo allows up to about 5 % pre-stretch
      # Buckling (seed 8.5.3, figure 82: an unpressurised tube pushed shorter "resists contraction
      # until [it] suddenly buckle[s]"). ASSUMPTIONS, fixed before any reflex comparison was run:
      # the DMSP-20 tube is a chloroprene hose of 20 mm inner diameter (Festo) and, we assume,
      # 26 mm outer, E about 5 MPa. In compression its wall carries E A = 5 MPa * 2.07 cm^2 =
      # 1.0 kN per unit of contraction beyond the free length; it collapses at the Euler load of a
      # pinned tube, pi^2 E I / l^2 = 45 N for I = 1.46e-8 m^4 and the robot's typical 5 in muscle
      # (26 N at 6.5 in, 70 N at 4 in: one force for all lengths is a further simplification);
      # once buckled a tenth of it remains. The tensioning_reflex scenario also runs the collapse
      # force halved and doubled.
      buckling: {enabled: true, stiffness: 1.0e3 N, collapse_force: 45 N, residual: 0.1}
      fitting_volume: 2 cm^3
      note: "Festo DMSP-20; a, b and sarosi fitted to Martens and Boblan (2017), appendix A1"
  valves:
    flow_model: seed                    # eqs. 41-43
    area_flow_coefficient: 1.8e-5 ft^2  # A_p*C_q, Nelson (seed section 5.3.2)
    sonic_conductance: 3.3e-9 m^4*s/kg  # ISO 6358 C equivalent to the above at 20 C (0.33 L/s/bar)
    critical_ratio: 0.3                 # ISO 6358 b (ASSUMPTION: typical of small solenoid valves)
    open_delay: 2 ms                    # Matrix series 850 (seed section 5.3.1)
    close_delay: 5 ms
  supply:
    kind: finite
    regulator_pressure_gauge: 90 psi    # seed section 8.2
    regulator_conductance: 3e-8 m^4*s/kg  # ASSUMPTION: about nine fully open inlet valves' worth
    line_volume: 50 cm^3                # ASSUMPTION: manifold and hose
  pwm_period: 20 ms                     # ASSUMPTION: the seed gives no PWM period
  polytropic_exponent: 1.2
  temperature: 293.15 K
  atmosphere_absolute: 101.325 kPa
  reflex_tension: 10 N
  joints:
    front:
      gamma: {moment_arm: 0.6 in, reference_angle: -32.16 deg, efficiency: 1.0,
        flexor: {muscles: [{type: dmsp20, nominal_length: 4 in, contraction_at_reference: 11%}]},
        extensor: {muscles: [{type: dmsp20, nominal_length: 4 in, contraction_at_reference: 11%}]}}
      beta: {moment_arm: 1 in, reference_angle: -35 deg, efficiency: 1.0,
        flexor: {muscles: [{type: dmsp20, nominal_length: 6.5 in, contraction_at_reference: 11%}]},
        extensor: {muscles: [{type: dmsp20, nominal_length: 6.5 in, contraction_at_reference: 11%}]}}
      alpha: {moment_arm: 0.6 in, reference_angle: 55 deg, efficiency: 1.0,
        flexor: {muscles: [{type: dmsp20, nominal_length: 4 in, contraction_at_reference: 11%}]},
        extensor: {muscles: [{type: dmsp20, nominal_length: 4 in, contraction_at_reference: 11%}]}}
      cf: {moment_arm: 0.8 in, reference_angle: 25 deg, efficiency: 1.0,
        flexor: {muscles: [{type: dmsp20, nominal_length: 5 in, contraction_at_reference: 11%}]},
        extensor: {muscles: [{type: dmsp20, nominal_length: 5 in, contraction_at_reference: 11%}]}}
      ft: {moment_arm: 0.8 in, reference_angle: 0 deg, efficiency: 1.0,
        flexor: {muscles: [{type: dmsp20, nominal_length: 5 in, contraction_at_reference: 11%}]},
        extensor: {muscles: [{type: dmsp20, nominal_length: 5 in, contraction_at_reference: 11%}]}}
    middle:
      beta: {moment_arm: 0.6 in, reference_angle: -30 deg, efficiency: 1.0,
        flexor: {muscles: [{type: dmsp20, nominal_length: 4 in, contraction_at_reference: 11%}]},
        extensor: {muscles: [{type: dmsp20, nominal_length: 4 in, contraction_at_reference: 11%}]}}
      alpha: {moment_arm: 0.6 in, reference_angle: 45 deg, efficiency: 1.0,
        flexor: {muscles: [{type: dmsp20, nominal_length: 4 in, contraction_at_reference: 11%}]},
        extensor: {muscles: [{type: dmsp20, nominal_length: 4 in, contraction_at_reference: 11%}]}}
      cf: {moment_arm: 0.6 in, reference_angle: 15 deg, efficiency: 1.0,
        flexor: {muscles: [{type: dmsp20, nominal_length: 4 in, contraction_at_reference: 11%}]},
        extensor: {muscles: [{type: dmsp20, nominal_length: 4 in, contraction_at_reference: 11%}, {type: dmsp20, nominal_length: 4 in, contraction_at_reference: 11%}]}}
      ft: {moment_arm: 1 in, reference_angle: 0 deg, efficiency: 1.0,
        flexor: {muscles: [{type: dmsp20, nominal_length: 6.5 in, contraction_at_reference: 11%}]},
        extensor: {muscles: [{type: dmsp20, nominal_length: 6.5 in, contraction_at_reference: 11%}]}}
    rear:
      beta: {moment_arm: 0.6 in, reference_angle: -7.5 deg, efficiency: 1.0,
        flexor: {muscles: [{type: dmsp20, nominal_length: 4 in, contraction_at_reference: 11%}]},
        extensor: {muscles: [{type: dmsp20, nominal_length: 4 in, contraction_at_reference: 11%}]}}
      cf: {moment_arm: 0.6 in, reference_angle: 20 deg, efficiency: 1.0,
        flexor: {muscles: [{type: dmsp20, nominal_length: 4 in, contraction_at_reference: 11%}]},
        extensor: {muscles: [{type: dmsp20, nominal_length: 4 in, contraction_at_reference: 11%}, {type: dmsp20, nominal_length: 4 in, contraction_at_reference: 11%}]}}
      ft: {moment_arm: 1 in, reference_angle: 0 deg, efficiency: 1.0,
        flexor: {muscles: [{type: dmsp20, nominal_length: 6.5 in, contraction_at_reference: 11%}]},
        extensor: {muscles: [{type: dmsp20, nominal_length: 6.5 in, contraction_at_reference: 11%}]}}

# Joint angle sensors (seed sections 8.1, 8.5.2): potentiometers and flex sensors read by an 8-bit
# A/D board, calibrated as reading = b + m * degrees (table 11). The file is shared with the
# hardware backend; its header says how each row was read (rows 19-23, printed "Right Rear", are
# the right front leg; gamma is in the appendix convention, the other joints in the engine's).
# Four final-ROM ends lie up to 3 deg beyond the A/D's 0..255 (LF.gamma 2.96, LF.alpha 0.97,
# RF.alpha 1.00, RM.cf 0.33 deg): their readings saturate there.
sensors:
  calibration: ../../hardware/robot5_joint_calibration.csv
  check_rom: final
  rom_tolerance: 3 deg
  # The walking scenarios run the design ROM, which the table (tuned to the final ROM) does not
  # read everywhere: rezero shifts those joints' offsets b (gains m kept) and says so on stderr.
  rezero: true
