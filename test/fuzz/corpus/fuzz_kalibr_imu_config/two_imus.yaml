imu0:
  accelerometer_noise_density: 1.0e-3
  accelerometer_random_walk: 2.0e-4
  gyroscope_noise_density: 1.0e-4
  gyroscope_random_walk: 1.0e-5
  update_rate: 200.0
imu1:
  accelerometer_noise_density: 2.0e-3
  accelerometer_random_walk: 3.0e-4
  gyroscope_noise_density: 2.0e-4
  gyroscope_random_walk: 2.0e-5
  update_rate: 400.0
  rostopic: /imu1
