sensor_type: imu
comment: simulated IMU

T_BS:
  cols: 4
  rows: 4
  data: [1.0, 0.0, 0.0, 0.0,
         0.0, 1.0, 0.0, 0.0,
         0.0, 0.0, 1.0, 0.0,
         0.0, 0.0, 0.0, 1.0]
rate_hz: 100

gyroscope_noise_density: 2.0e-04
gyroscope_random_walk: 3.0e-05
accelerometer_noise_density: 3.0e-3
accelerometer_random_walk: 4.0e-3
