# Ground walking with the pre-planned tripod under stance force control (issue: the seed's 10.4 and
# 10.7): every line on a pressure loop; swing legs track the IK targets through torque and
# stiffness demands, stance legs carry the weight and a posture correction from the plane through
# the stance feet (forward kinematics of the measured angles), switched on the measured foot height.
# The position-controlled run of the same robot is ground_walking_tripod.yaml.
#   blaberus run scenarios/stance_ground_walking_tripod.yaml
schema_version: 1
extends: [ground_walking_tripod.yaml]
name: stance_ground_walking_tripod
description: Robot V ground walking, pre-planned tripod, stance force and stiffness control, swing position tracking, on Bullet.
joint_control:
  kind: stance_force
