# Trains the middle-leg IK network (12 hidden units). The box covers the middle validation path
# (y = -12 in, x -9..-1 in, swing apex z = -6 in) with a margin, y planes off the path plane.
schema_version: 1
name: ik_train_middle
description: Middle-leg IK network for Robot V, design ROM.
extends: ik_train_front.yaml
ik_train:
  leg: RM
  box: {x: [-10 in, 0 in], y: [-13.25 in, -10.75 in], z: [-9.5 in, -5.5 in], spacing: 0.5 in}
  hidden: 12
  weights_out: ik/robot5_middle.json
