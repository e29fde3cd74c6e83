# No schema_version.
name: missing_schema_version
task: workspace
robot: ../../../scenarios/robots/robot5.yaml
