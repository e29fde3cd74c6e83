# The right front leg's workspace sweep, with snapshots: the robot (other legs at their ROM
# middle) while the swept leg moves its joints from their minima to their maxima over the task's
# one-second motion; single frames from two views, a 100 ms sequence with a contact sheet (and
# an MP4 when ffmpeg is installed).
schema_version: 1
extends: workspace_front.yaml
name: render_workspace_front
description: workspace of RF with OSMesa snapshots of the sweep
workspace:
  samples_per_joint: 9
render:
  at: [0 s, 0.5 s, 1 s]
  every: 100 ms
  views: [iso, side]
  width: 640
  height: 400
  supersample: 2
