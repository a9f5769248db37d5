# obscal::initialization -- initial values for the calibrator without user input: time offset by
# cross-correlation, extrinsic rotation by hand-eye alignment, world alignment and lever arm by
# least squares. ROS-free; Eigen only (the SVD fits are a few lines, so no OpenCV).
obscal_engine_library(initialization
  SOURCES
  src/grid_signal.cpp
  src/grid_correlation.cpp
  src/lag_search.cpp
  src/signal_stream.cpp
  src/off_grid_refinement.cpp
  src/time_offset.cpp
  src/nearest_rotation.cpp
  src/extrinsic_rotation.cpp
  src/lever_arm.cpp
  src/alignment.cpp
  PUBLIC obscal::core Eigen3::Eigen)
