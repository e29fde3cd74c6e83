# No task: a scenario must say what it does.
schema_version: 1
name: missing_task
robot: ../../../scenarios/robots/robot5.yaml
