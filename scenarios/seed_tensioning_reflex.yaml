# The tensioning reflex (seed 8.5.3, figures 83-86) on the seed-faithful preset: the seed's P
# control, eq. 40 muscles, switching valves (presets/seed.yaml), which is the controller the seed's
# figures were made with; tensioning_reflex.yaml is the same comparison on the improved preset.
#   blaberus run scenarios/seed_tensioning_reflex.yaml
schema_version: 1
extends: [tensioning_reflex.yaml, presets/seed.yaml]
name: seed_tensioning_reflex
description: Robot V air walking with and without the tensioning reflex on the seed-faithful preset, buckling on, collapse force x0.5, x1, x2 (figures 83-86).
