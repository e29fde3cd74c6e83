# A muscle across two joints: the front CF flexor also crosses the FT joint.
schema_version: 1
extends: ../../../scenarios/joint_step.yaml
robot:
  pneumatics:
    joints:
      front:
        cf:
          flexor:
            muscles:
              - type: dmsp20
                nominal_length: 5 in
                contraction_at_reference: 11%
                also_spans:
                  - {joint: ft, moment_arm: 0.5 in, reference_angle: 0 deg, shortens_with: positive}
