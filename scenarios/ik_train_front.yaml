# Trains the front-leg IK network (seed section 3.4): MMP solutions on a grid of foot targets,
# a 15-unit sigmoid hidden layer, Levenberg-Marquardt with a held-out validation set.
#   blaberus ik train scenarios/ik_train_front.yaml     (installs ik/robot5_front.json)
# The box covers the front validation path (y = -10 in, x 0..8 in, swing apex z = -4.8 in)
# with a margin; its y planes (-11.25, -10.75, ... -8.75) never contain the path, so no
# validation point is a training point. The seed's own front box (x -12..2 in) misses the path.
schema_version: 1
name: ik_train_front
description: Front-leg IK network for Robot V, design ROM.
task: ik_train
seed: 1
robot: robots/robot5.yaml
ik_train:
  leg: RF
  box: {x: [-1 in, 9 in], y: [-11.25 in, -8.75 in], z: [-10 in, -4 in], spacing: 0.5 in}
  hidden: 15
  max_iterations: 400
  restarts: 2
  weights_out: ik/robot5_front.json
