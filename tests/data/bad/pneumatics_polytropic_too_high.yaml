# The polytropic exponent must lie between isothermal (1) and adiabatic (1.4).
schema_version: 1
extends: ../../../scenarios/joint_step.yaml
robot:
  pneumatics:
    polytropic_exponent: 1.6
