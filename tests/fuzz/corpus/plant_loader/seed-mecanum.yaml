# A mecanum robot matching the real figures of docs/firmware-reference.md (wheel radius
# 37.5 mm, about 0.0031 rad/s per BEMF count, about 1400 counts at 85 % PWM). Every key, unit and
# default, and where each number comes from: docs/plant-file.md.
physics_step_us: 1000
map: ../maps/arena.yaml
chassis:
  kind: mecanum
  mass_kg: 2.0
  length_m: 0.22
  width_m: 0.20
  wheel_radius_m: 0.0375
  wheelbase_m: 0.16
  track_width_m: 0.18
  friction_coefficient: 0.9
  slip_speed_m_s: 0.05
motor:
  resistance_ohm: 8.0
  inductance_h: 0.002
  ke_v_s_rad: 0.01135
  kt_nm_a: 0.01135
  gear_ratio: 50
  rotor_inertia_kg_m2: 1.0e-6
  wheel_inertia_kg_m2: 5.0e-5
  viscous_nm_s_rad: 0.0460
  coulomb_nm: 0.0266
  stiction_nm: 0.032
battery:
  open_circuit_v: 7.6
  internal_resistance_ohm: 0.12
  quiescent_current_a: 0.25
  adc_divider: 4.0
bemf_sense:
  divider: 2.18
  noise_counts: 2.0
  offset_counts_min: 20
  offset_counts_max: 40
  gain_spread: 0.02
imu:
  gyro_noise_dps: 0.05
  gyro_bias_dps: 0.1
  bias_walk_dps_per_sqrt_s: 0.005
  mounting: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
wiring:
  - {port: 0, wheel: front_left, polarity: normal}
  - {port: 1, wheel: front_right, polarity: normal}
  - {port: 2, wheel: back_left, polarity: normal}
  - {port: 3, wheel: back_right, polarity: normal}
analog_sensors:
  - {channel: 0, kind: reflectance, x_m: 0.10, y_m: 0.0, floor_counts: 200, tape_counts: 3500, noise_counts: 10}
digital_sensors:
  - {channel: 0, kind: front_bumper}
