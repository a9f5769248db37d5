%YAML:1.0

cam0:
  T_imu_cam: #rotation from camera to IMU, position of camera in IMU
    - [0.0, -1.0, 0.0, -0.02]
    - [1.0, 0.0, 0.0, -0.06]
    - [0.0, 0.0, 1.0, 0.01]
    - [0.0, 0.0, 0.0, 1.0]
  cam_overlaps: []
  camera_model: pinhole
  distortion_coeffs: [0.0034823894022493434, 0.0007150348452162257, -0.0020532361418706202, 0.00020293673591811182]
  distortion_model: equidistant
  intrinsics: [190.97847715128717, 190.9733070521226, 254.93170605935475, 256.8974428996504] #fu, fv, cu, cv
  resolution: [512, 512]
  rostopic: /cam0/image_raw
