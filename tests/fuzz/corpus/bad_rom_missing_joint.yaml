schema_version: 1
extends: ../../../scenarios/workspace_right_legs.yaml
workspace:
  rom: partial
robot:
  rom:
    partial:
      RF: {gamma: [-52.16 deg, -12.16 deg], beta: [-70 deg, 0 deg], alpha: [45 deg, 65 deg], cf: [0 deg, 50 deg], ft: [-30 deg, 30 deg]}
      LF: {gamma: [12.16 deg, 52.16 deg], beta: [-70 deg, 0 deg], alpha: [-65 deg, -45 deg], cf: [-50 deg, 0 deg], ft: [-30 deg, 30 deg]}
      RM: {beta: [-50 deg, -10 deg], alpha: [30 deg, 60 deg], cf: [0 deg, 30 deg]}
      LM: {beta: [-50 deg, -10 deg], alpha: [-60 deg, -30 deg], cf: [-30 deg, 0 deg], ft: [-40 deg, 40 deg]}
      RR: {beta: [-20 deg, 5 deg], cf: [0 deg, 40 deg], ft: [-40 deg, 40 deg]}
      LR: {beta: [-20 deg, 5 deg], cf: [-40 deg, 0 deg], ft: [-40 deg, 40 deg]}
