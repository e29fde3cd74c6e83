schema_version: 1
extends: extends_self.yaml
name: extends_self
