schema_version: 1
task: workspace
robot: robots/no_such_robot.yaml
