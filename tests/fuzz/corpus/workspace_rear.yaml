# Workspace of the right rear leg (seed chapter 3.1): point cloud, extents, projection figures.
schema_version: 1
extends: workspace_right_legs.yaml
name: workspace_rear
description: Foot workspace of the right rear leg over the design ranges of motion (tables 2, 4, 6).
workspace:
  legs: [RR]
  samples_per_joint: 41         # 3 joints: a dense cloud for the stance slice
