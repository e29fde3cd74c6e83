# The tensioning reflex against buckling (seed section 8.5.3, figures 82-86): air walking with the
# pre-planned tripod, run without and then with the reflex from the same initial state, at the
# robot file's collapse force and at half and twice it. With buckling on (robots/robot5.yaml) a
# muscle pushed shorter than its free length resists only up to its collapse force, so a joint
# whose antagonist went slack loses its hold; the reflex keeps every muscle inflated to the
# offline minimum its joint angle needs. Both runs start from the start pose's precharge, as every
# walking run does and as the hardware backend's start ramp leaves the robot; air walking is
# chaotic, so each case is an ensemble of members runs and the cases are compared by their means.
# This file is the improved preset (PD control); seed_tensioning_reflex.yaml is the seed's robot.
# Writes reflex_comparison.json, the leg's joint and foot errors and their ratios in report.md and
# the figures reflex_joint_angles_RF.
#   blaberus run scenarios/tensioning_reflex.yaml
schema_version: 1
extends: air_walking_tripod.yaml
name: tensioning_reflex
description: Robot V air walking with and without the tensioning reflex, buckling on, collapse force x0.5, x1, x2, 8 runs each (figures 83-86).
task: tensioning_reflex
walking:
  duration: 8 s
  settle: 0 s          # the start counts (the seed averages over 5 cycles of the walk; 8 s is about 6.7 cycles of 1.2 s)
  initial: {precharge: inverse_statics}
tensioning_reflex:
  leg: RF
  collapse_scales: [0.5, 1, 2]
  members: 8
