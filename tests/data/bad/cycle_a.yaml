schema_version: 1
extends: cycle_b.yaml
name: cycle_a
