# A Latin-1 file: the name is not UTF-8 text.
schema_version: 1
extends: ../../../scenarios/workspace_right_legs.yaml
name: café
