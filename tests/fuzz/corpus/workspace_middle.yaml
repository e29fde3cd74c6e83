# Workspace of the right middle leg (seed chapter 3.1): point cloud, extents, projection figures.
schema_version: 1
extends: workspace_right_legs.yaml
name: workspace_middle
description: Foot workspace of the right middle leg over the design ranges of motion (tables 2, 4, 6).
workspace:
  legs: [RM]
  samples_per_joint: 15
