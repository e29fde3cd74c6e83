# Trains the rear-leg IK network (9 hidden units; the 3-joint rear leg is solved exactly by MMP).
# The box covers the rear validation path (y = -10 in, x -14..-10 in, swing apex z = -6 in).
schema_version: 1
name: ik_train_rear
description: Rear-leg IK network for Robot V, design ROM.
extends: ik_train_front.yaml
ik_train:
  leg: RR
  box: {x: [-15 in, -9 in], y: [-11.25 in, -8.75 in], z: [-9.5 in, -5.5 in], spacing: 0.5 in}
  hidden: 9
  weights_out: ik/robot5_rear.json
