# Air walking with the Cruse network, seed-faithful preset (scenarios/presets/seed.yaml): the
# seed's P control, eq. 40 muscles, switching valves and spring-damper ground, beside the
# improved preset of air_walking_cruse.yaml. The README's results table puts the two side by side.
#   blaberus run scenarios/seed_air_walking_cruse.yaml
schema_version: 1
extends: [air_walking_cruse.yaml, presets/seed.yaml]
name: seed_air_walking_cruse
description: Robot V air walking, Cruse network, seed-faithful preset (P control, eq. 40, switching valves, spring-damper ground).
