# Figure 92 (seed 9.4): Robot III's and Robot V's front legs at the same joint angles, beta -45 deg
# (the text) and +45 deg (the caption), alpha 45 deg, every other joint 0. Is the front foot ahead
# of its BC joint? The contact sheet shows the four poses side by side (top and side views).
#   blaberus study run scenarios/studies/forward_swing_r3_vs_r5.yaml
schema_version: 1
name: forward_swing_r3_vs_r5
description: Robot III and Robot V front legs at beta -45 / +45 deg, alpha 45 deg (figure 92); the foot relative to the BC joint.
task: study
seed: 1
study:
  base: ../forward_swing_pose.yaml
  vary:
    - {key: robot, values: [../robots/robot5.yaml, ../robots/robot3.yaml]}
    - {key: pose.legs.front.beta, values: [-45 deg, 45 deg]}
  metrics: [RF foot x from its BC joint, RF foot y from its BC joint, RF foot z from its BC joint, RF joints outside the ROM]
