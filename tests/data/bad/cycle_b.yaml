schema_version: 1
extends: cycle_a.yaml
name: cycle_b
