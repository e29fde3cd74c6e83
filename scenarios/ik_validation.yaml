# The seed's network validation (section 3.5): the three desired foot loops through our trained
# networks, through MMP, and through the seed's own printed networks, then forward kinematics.
#   blaberus run scenarios/ik_validation.yaml
schema_version: 1
name: ik_validation
description: Desired vs actual foot paths and their errors for NN and MMP IK (figures 30-32).
task: ik_validation
robot: robots/robot5.yaml
ik:
  method: nn
  weights: {front: ik/robot5_front.json, middle: ik/robot5_middle.json, rear: ik/robot5_rear.json}
ik_validation:
  legs: [RF, RM, RR]
  methods: [nn, mmp]
  samples: 240
  period: 1.2 s
  seed_networks: {middle: ik/seed_middle.json, rear: ik/seed_rear.json}
