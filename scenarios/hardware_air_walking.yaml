# Air walking on the real robot: air_walking_tripod.yaml with one key changed, `backend: hardware`,
# and the `hardware:` block that says where Robot V's I/O board is and how its channels map.
# Without a robot, blaberus-board (the board emulator, with this scenario's Bullet plant behind
# it) answers on the same address:
#   blaberus hw keygen output/board.key
#   blaberus-board scenarios/hardware_air_walking.yaml &
#   blaberus run scenarios/hardware_air_walking.yaml
schema_version: 1
extends: air_walking_tripod.yaml
name: hardware_air_walking
description: Robot V air walking, pre-planned tripod, NN IK, PD control, on the robot's I/O board (udp; blaberus-board emulates it).
backend: hardware
hardware:
  channel_map: ../hardware/robot5/channel_map.csv
  pressure_calibration: ../hardware/robot5/pressure_calibration.csv
  safe_state: hold_air
  transport:
    kind: udp
    key_file: ../output/board.key
    connect_timeout: 20 s        # the board may be started together with the run
    udp: {peer: 127.0.0.1, port: 47000, local_port: 47001}
  safety: {watchdog: 50 ms}
