cam0:
  cam_overlaps: []
  camera_model: pinhole
  distortion_coeffs: []
  distortion_model: none
  intrinsics: [500.0, 500.0, 320.0, 240.0]
  resolution: [640, 480]
  rostopic: '/cam0/image raw'
