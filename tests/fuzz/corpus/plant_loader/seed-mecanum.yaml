# A mecanum robot matching the real figures of docs/firmware-reference.md (wheel radius
# 37.5 mm, about 0.0031 rad/s per BEMF count, about 1400 counts at 85 % PWM). Every key, unit and
# default, and where each number comes from: docs/plant-file.md.
physics_step: 1000 us
map: ../maps/arena.yaml
chassis:
  kind: mecanum
  mass: 2.0 kg
  length: 0.22 m
  width: 0.20 m
  wheel_radius: 0.0375 m
  wheelbase: 0.16 m
  track_width: 0.18 m
  friction_coefficient: 0.9
  slip_speed: 0.05 m/s
motor:
  resistance: 8.0 ohm
  inductance: 0.002 H
  ke: 0.01135 V*s/rad
  kt: 0.01135 N*m/A
  gear_ratio: 50
  rotor_inertia: 1.0e-6 kg*m^2
  wheel_inertia: 5.0e-5 kg*m^2
  viscous: 0.0460 N*m*s/rad
  coulomb: 0.0266 N*m
  stiction: 0.032 N*m
battery:
  open_circuit: 7.6 V
  internal_resistance: 0.12 ohm
  quiescent_current: 0.25 A
  adc_divider: 4.0
bemf_sense:
  divider: 2.18
  noise: 2.0 counts
  offset_min: 20 counts
  offset_max: 40 counts
  gain_spread: 0.02
imu:
  gyro_noise: 0.05 deg/s
  gyro_bias: 0.1 deg/s
  bias_walk: 0.005 deg/s/sqrt(s)
  mounting: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
wiring:
  - {port: 0, wheel: front_left, polarity: normal}
  - {port: 1, wheel: front_right, polarity: normal}
  - {port: 2, wheel: back_left, polarity: normal}
  - {port: 3, wheel: back_right, polarity: normal}
analog_sensors:
  - {channel: 0, kind: reflectance, x: 0.10 m, y: 0.0 m, floor: 200 counts, tape: 3500 counts, noise: 10 counts}
digital_sensors:
  - {channel: 0, kind: front_bumper}
