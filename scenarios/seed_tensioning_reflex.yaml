# The tensioning reflex (seed 8.5.3, figures 83-86) on the seed's robot: the seed-faithful preset's
# P control and switching valves (presets/seed.yaml), with the muscle the robot had. Figures 83-86
# are measurements on Robot V (tests 175 and 176), not the seed's simulation, so the muscles follow
# the DMSP-20's measured law (the Sarosi fit, robots/robot5.yaml) instead of the simulation's
# eq. 40: a Festo tube has a threshold pressure below which it is slack, which is what the reflex
# fills; under eq. 40 every muscle at any gauge pressure is taut up to 23 % contraction, so no
# line's minimum exceeds 33 kPa and the reflex changes nothing (README "The tensioning reflex").
# tensioning_reflex.yaml is the same comparison on the improved preset.
#   blaberus run scenarios/seed_tensioning_reflex.yaml
schema_version: 1
extends: [tensioning_reflex.yaml, presets/seed.yaml]
name: seed_tensioning_reflex
description: Robot V air walking with and without the tensioning reflex on the seed's robot (P control, switching valves, the measured muscle), buckling on, collapse force x0.5, x1, x2, 8 runs each (figures 83-86).
pneumatics:
  force_model: sarosi   # the robot's measured muscle: figures 83-86 are hardware measurements
