# The gamma rotation test (seed 9.5.3, figures 108-109): "All joint desired angles are the same
# throughout all the tests except the Gamma joint ... rotates by 0.2 radian inside or outside";
# once the robot stands still, the joint torques of all legs are summed. Here: standing on the
# floor (standing.yaml: dropped in the pose, precharged by the inverse statics, every joint held
# by the ground gains), every gamma joint offset from the pose by -0.3 .. 0.3 rad
# (walking.initial.offsets; positive = outward, each foot away from the body's middle along the
# body; negative = inward), on Robot V (a gamma on the front legs only) and on the cockroach
# model (robots/cockroach.yaml, a gamma on every leg, standing in poses/cockroach_standing.yaml).
# 0.3 rad is as far as Robot V's design ROM lets its front gamma turn from the pose's -32 deg
# (-52.16 .. -12.16 deg). The metrics: the summed |joint torque| by the inverse statics at the
# start pose and as the simulation's muscles give it after settling, and the six feet's static
# stability margin.
#   blaberus study run scenarios/studies/gamma_rotation_test.yaml
schema_version: 1
name: gamma_rotation_test
description: Standing, every gamma offset -0.3 .. 0.3 rad (inward .. outward), Robot V and the cockroach model; total joint torque and stability margin.
task: study
seed: 1
study:
  base: ../standing.yaml
  # The cockroach model has no shipped IK networks; a standing run holds its pose and solves no
  # foot targets, so MMP (any chain) is only what the controller is built with.
  set: {ik.method: mmp, walking.duration: 5 s, walking.settle: 3 s}
  vary:
    # Written out: a range's sum of steps gives 5.6e-17 rad for the middle value, not 0.
    - {key: walking.initial.offsets.gamma, values: [-0.3 rad, -0.2 rad, -0.1 rad, 0 rad, 0.1 rad, 0.2 rad, 0.3 rad]}
    - keys: [robot, walking.initial.pose]
      values:
        - [../robots/robot5.yaml, ../poses/standing.yaml]
        - [../robots/cockroach.yaml, ../poses/cockroach_standing.yaml]
  metrics: ["total |joint torque| standing, inverse statics at the start pose", "total |joint torque| standing, simulation mean after settle",
            "static stability margin, six feet at the start pose", "static stability margin, tripod RF LM RR", min body height,
            body bounce peak-to-peak, "joints short of torque standing, at the start pose", "standing torque / capacity, worst joint"]
