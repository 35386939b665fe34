# A two-wheel differential robot with a rear caster, same motors and sensing as mecanum.yaml.
# Keys and defaults: docs/plant-file.md.
physics_step: 1000 us
map: ../maps/arena.yaml
chassis:
  kind: differential
  mass: 1.5 kg
  length: 0.20 m
  width: 0.18 m
  wheel_radius: 0.0375 m
  track_width: 0.16 m
  drive_load_fraction: 0.8
  caster_x: -0.08 m
  caster_rolling_coefficient: 0.02
wiring:
  - {port: 0, wheel: left, polarity: normal}
  - {port: 1, wheel: right, polarity: normal}
analog_sensors:
  - {channel: 0, kind: reflectance, x: 0.09 m, y: 0.0 m}
digital_sensors:
  - {channel: 0, kind: front_bumper}
