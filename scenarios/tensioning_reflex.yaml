# The tensioning reflex against buckling (seed section 8.5.3, figures 82-86): air walking with the
# pre-planned tripod, run without and then with the reflex from the same initial state, at the
# robot file's collapse force and at half and twice it. With buckling on (robots/robot5.yaml) a
# muscle pushed shorter than its free length resists only up to its collapse force, so a joint
# whose antagonist went slack loses its hold; the reflex keeps every muscle inflated to the
# offline minimum its joint angle needs. Writes reflex_comparison.json, the leg's joint and foot
# errors side by side in report.md and the figures reflex_joint_angles_RF.
#   blaberus run scenarios/tensioning_reflex.yaml
schema_version: 1
extends: air_walking_tripod.yaml
name: tensioning_reflex
description: Robot V air walking with and without the tensioning reflex, buckling on, collapse force x0.5, x1, x2 (figures 83-86).
task: tensioning_reflex
walking:
  duration: 8 s
  settle: 0 s          # the start counts: both runs begin with every muscle vented
  initial: {precharge: none}
tensioning_reflex:
  leg: RF
  collapse_scales: [0.5, 1, 2]
