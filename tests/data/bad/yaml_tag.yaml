schema_version: 1
extends: ../../../scenarios/workspace_right_legs.yaml
name: !include other.yaml
