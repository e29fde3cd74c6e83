# Workspace of the right front leg (seed chapter 3.1): point cloud, extents, projection figures.
schema_version: 1
extends: workspace_right_legs.yaml
name: workspace_front
description: Foot workspace of the right front leg over the design ranges of motion (tables 2, 4, 6).
workspace:
  legs: [RF]
  samples_per_joint: 9          # 5 joints: 9^5 = 59,049 poses
