# Are the actuators strong enough (seed 10.4)? Ground walking with the tripod; per joint the
# torque standing on six feet needs at the start pose against the most its muscle pair gives at
# the supply pressure, there and at the weakest angle of its ROM (balance.actuator_capacity in
# each variant's walking_metrics.json). The seed gives no moment arms: this robot file assumes
# them, so the study scales every arm by 0.75, 1 and 1.25 and reports how the answer moves.
#   blaberus study run scenarios/studies/actuator_capacity.yaml
schema_version: 1
name: actuator_capacity
description: Ground walking, tripod, every moment arm x0.75 / x1 / x1.25; standing torque against the pairs' capacity at 90 psi.
task: study
seed: 1
study:
  base: ../ground_walking_tripod.yaml
  set: {render: null}
  vary:
    - {key: robot.pneumatics.moment_arm_scale, values: [0.75, 1, 1.25]}
  metrics: ["joints short of torque standing, at the start pose", "joints short of torque standing, at the weakest angle of their ROM",
            "standing torque / capacity, worst joint", joints short of torque in ground walking, "walking torque / capacity, worst joint", forward velocity, min body height, RF.beta mean |error|,
            air per second at standard conditions]
