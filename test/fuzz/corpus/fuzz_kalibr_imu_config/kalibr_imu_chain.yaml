%YAML:1.0

imu0:
  T_i_b:
    - [1.0, 0.0, 0.0, 0.0]
    - [0.0, 1.0, 0.0, 0.0]
    - [0.0, 0.0, 1.0, 0.0]
    - [0.0, 0.0, 0.0, 1.0]
  accelerometer_noise_density: 1.0e-3
  accelerometer_random_walk: 2.0e-4
  gyroscope_noise_density: 1.0e-4
  gyroscope_random_walk: 1.0e-5
  rostopic: /imu0
  time_offset: 0.0
  update_rate: 200.0
  model: "kalibr"
