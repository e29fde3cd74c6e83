schema_version: 1
extends: no_such_base.yaml
name: extends_missing
