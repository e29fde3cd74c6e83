# The Cruse network's half of stance_control_comparison.yaml over four seeds. The network draws
# from the scenario's seed (the tripod does not: its runs are the same for every seed), and on the
# block and the wavy ground one 60 s run decides little: the same variant walked at -0.34 in/s in
# the comparison and at 2.1 in/s with another seed. Position control against stance force
# control, flat ground, the 1 in block and the wavy ground, reflex floor on, 60 s each.
# The README's stance control section reads the summary.
#   blaberus study run scenarios/studies/stance_control_cruse_seeds.yaml
schema_version: 1
name: stance_control_cruse_seeds
description: Cruse network, P vs stance force control, flat / 1 in block / wavy, four seeds, 60 s each.
task: study
seed: 1
study:
  base: ../seed_ground_walking_tripod.yaml
  set: {gait.generator: cruse, walking.duration: 60 s, walking.settle: 4 s, render: null, dynamics.terrain.step_x: 12 in,
        dynamics.terrain.step_height: 1 in, pneumatics.tensioning_reflex: true}
  vary:
    - {key: dynamics.terrain.kind, values: [flat, step, wavy]}
    - {key: joint_control.kind, values: [p, stance_force]}
    - {key: seed, values: [11, 12, 13, 14]}
  figures: {x: [dynamics.terrain.kind, joint_control.kind]}   # the seeds as markers: the spread
  metrics: [forward velocity, ground speed / stroke speed, stance feet speed / stroke speed, ground speed / stance feet speed,
            roll range per cycle, pitch range per cycle, fell, fell at, ground contacts of femur, air per metre walked at standard conditions]
