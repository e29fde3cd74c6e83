# Workspace sweep of Robot V's three right legs over the chapter 3 ranges of motion
# (seed figures 10-20). The default scenario of the Quick start.
schema_version: 1
name: workspace_right_legs
description: Foot workspaces of RF, RM and RR, their extents and X-Y / X-Z / Y-Z projections.
task: workspace
backend: kinematic
robot: robots/robot5.yaml
params:
  samples: 11
workspace:
  legs: [RF, RM, RR]
  rom: design
  samples_per_joint: ${samples}
  grid_cell: 0.25 in
  stance_slices:
    - {z: -8 in, y: -10 in}     # the rear leg's stance plane (seed section 3.1.3)
output:
  figure_formats: [png, svg]
