# Position control against stance force control (control/stance_control.h) on the seed-faithful
# model (presets/seed.yaml: P control, eq. 40 muscles, switching valves, spring-damper ground), for
# the tripod and the Cruse gait, on flat ground, the 1 in step and the wavy ground, 60 s each; and
# both with the tensioning reflex's floor off, because the stance controller keeps every line at or
# above that floor (issue 14: 35-60 % of the supply), which costs its stance legs their torque.
# The README's stance control section reads the summary.
#   blaberus study run scenarios/studies/stance_control_comparison.yaml
schema_version: 1
name: stance_control_comparison
description: P control vs stance force control, tripod and Cruse, flat / 1 in step / wavy, reflex floor on and off, 60 s each.
task: study
seed: 1
study:
  base: ../seed_ground_walking_tripod.yaml
  set: {walking.duration: 60 s, walking.settle: 4 s, render: null, dynamics.terrain.step_x: 12 in, dynamics.terrain.step_height: 1 in}
  vary:
    - {key: gait.generator, values: [tripod, cruse]}
    - {key: dynamics.terrain.kind, values: [flat, step, wavy]}
    - {key: joint_control.kind, values: [p, stance_force]}
    - {key: pneumatics.tensioning_reflex, values: [true, false]}
  figures: {x: [gait.generator, dynamics.terrain.kind]}   # six categories; controller x reflex as the series
  metrics: [forward velocity, ground speed / stroke speed, stance feet speed / stroke speed, ground speed / stance feet speed, body bounce peak-to-peak, roll range per cycle, pitch range per cycle, fell, fell at,
            ground contacts of femur, ground contacts of coxa_I, ground contacts of coxa_II, ground contacts of body,
            air per metre walked at standard conditions, joints short of torque in ground walking, "stance control: share of joint-ticks short of torque"]
