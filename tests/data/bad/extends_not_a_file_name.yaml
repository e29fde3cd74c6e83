schema_version: 1
extends: {file: base.yaml}
name: extends_not_a_file_name
