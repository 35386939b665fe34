# Mecanum, drive forward 30 cm: every wheel rolls forward. The robot file declares the right
# motors inverted, so the wiring below reverses them at the plant and the right ports are
# commanded negative on the wire.
format: 1
description: mecanum drives forward 30 cm, all four wheels forward
robot: ../../robots/mecanum.yaml
plant: ../../plants/mecanum.yaml
map: ../../xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx/map.yaml
wiring:
  - {port: 0, wheel: front_left}
  - {port: 1, wheel: front_right, polarity: reversed}
  - {port: 2, wheel: back_left}
  - {port: 3, wheel: back_right, polarity: reversed}
emulator:
  seed: 1
max_duration: 10 s
mission:
  - drive_forward: {distance: 30 cm, speed: 0.6}
    expect:
      reason: distance_reached
      wheels: {front_left: forward, front_right: forward, back_left: forward, back_right: forward}
      commands: {port0: positive, port1: negative, port2: positive, port3: negative}
expect:
  final_pose: {x: 30 cm, y: 0 cm, heading: 0 deg, position_tolerance: 3 cm, heading_tolerance: 5 deg}
