# obscal::models -- measurement models with analytic Jacobians and noise covariances.
obscal_engine_library(models
  SOURCES
  src/global_pose.cpp
  src/global_position.cpp
  src/landmark_in_camera.cpp
  src/pinhole_camera.cpp
  src/camera_projection.cpp
  src/calibration_target.cpp
  src/corner_observation.cpp
  src/relative_pose.cpp
  PUBLIC obscal::core)
