# A supply pressure written with a length unit.
schema_version: 1
extends: ../../../scenarios/joint_step.yaml
robot:
  pneumatics:
    supply:
      regulator_pressure_gauge: 90 in
