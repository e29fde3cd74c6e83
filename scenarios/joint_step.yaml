# One joint with its antagonistic pair: a step in desired angle under the seed's proportional
# joint control, run without and with the tensioning reflex (section 8.5.3, figures 83-84).
schema_version: 1
name: joint_step
description: Right front CF joint, 0 -> 20 deg step, P control, without and with the tensioning reflex.
task: joint_step
robot: robots/robot5.yaml
pneumatics:
  force_model: sarosi
  valve_model: averaged
  substep: 0.5 ms
joint_control:
  kind: p
  gains: {kp: 4 rad^-1}      # 100 % duty at 14 deg of error
  deadband: 2%
joint_step:
  joint: RF.cf
  from: 10 deg
  to: 30 deg
  step_time: 0.3 s
  duration: 1.5 s
  # ASSUMPTION: femur + tibia about the CF axis (table 8 masses at about half the segment
  # lengths), and viscous damping for the muscles' viscoelastic losses (about 0.3 of critical).
  inertia: 4e-3 kg*m^2
  damping: 0.4 kg*m^2/s/rad
  load: 0 N*m
  control_rate: 100 Hz
