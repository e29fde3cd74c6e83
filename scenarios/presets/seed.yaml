# The seed-faithful preset: Robot V as the seed's simulation had it (chapter 5, section 7.1),
# where the seed says what it was, and our stated assumption where it does not. A walking
# scenario becomes seed-faithful by extending its improved file and then this one:
#   extends: [ground_walking_tripod.yaml, presets/seed.yaml]
# What differs from the improved preset (the shipped walking scenarios):
#   - P control of every joint (7.1: "a proportional (P) controller"), no velocity term;
#   - the muscle force of eq. 40 (Tondu-Lopez, with the fitted a, b) instead of the Sarosi fit;
#   - switching valves: each valve really opens and closes inside its PWM period (ASSUMPTION:
#     the seed gives no period; 20 ms, the robot file's pwm_period), integrated at 0.1 ms;
#   - the seed's ground: point feet on a linear spring, a viscous damper and Coulomb friction
#     (5.5; its parameters are assumptions, README "The seed's ground").
# Both presets share the robot file: the centre of mass over the rear legs' BC joints, the
# buckling model, the tensioning reflex's offline minimum pressures and the 8-bit angle sensors.
schema_version: 1
pneumatics:
  force_model: tondu_lopez
  valve_model: switching
  substep: 0.1 ms
joint_control:
  kind: p
  gains: {kp: 6 rad^-1, kd: 0 s/rad}
  ground:
    gains: {kp: 6 rad^-1, kd: 0 s/rad}
dynamics:
  ground: {model: spring_damper}
