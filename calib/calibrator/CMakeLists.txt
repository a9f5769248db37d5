# obscal::calib -- the sliding-window calibrator with its observability gate.
find_package(Threads REQUIRED)  # the split-half check calibrates its two halves concurrently
obscal_engine_library(calib
  SOURCES
  src/calibrator.cpp
  src/calibrator_estimate.cpp
  src/calibrator_stream.cpp
  src/gated_solver.cpp
  src/global_sensor_model.cpp
  src/initialiser.cpp
  src/whole_recording_model.cpp
  src/imu_initialisation.cpp
  src/imu_keyframe_start.cpp
  src/imu_stream.cpp
  src/local_stream.cpp
  src/pose_sensor_model.cpp
  src/position_sensor_model.cpp
  src/sliding_window.cpp
  src/odometry_walk.cpp
  src/calibration_gate.cpp
  src/calibration_pin.cpp
  src/cost_functions.cpp
  src/imu_cost_functions.cpp
  src/target_corners_cost.cpp
  src/target_image_measurement.cpp
  src/reprojection_statistics.cpp
  src/factor.cpp
  src/consistency_check.cpp
  src/marginalization.cpp
  src/measurement_log.cpp
  src/noise_levels.cpp
  src/local_level.cpp
  src/walk_centre.cpp
  src/options_validation.cpp
  src/translation_frame.cpp
  PUBLIC obscal::models obscal::stm obscal::initialization obscal::observability Ceres::ceres
  PRIVATE Threads::Threads)
