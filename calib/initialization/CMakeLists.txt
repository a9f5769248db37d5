# obscal::initialization -- initial values for the calibrator without user input: time offset by
# cross-correlation, extrinsic rotation by hand-eye alignment, world alignment and lever arm by
# least squares (Eigen only: the SVD fits are a few lines), and the camera pose in a calibration
# target's frame from one image (OpenCV's planar PnP, IPPE, then our own refinement).
find_package(OpenCV 4 REQUIRED COMPONENTS core calib3d)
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
  src/target_pose.cpp
  PUBLIC obscal::core obscal::models Eigen3::Eigen
  PRIVATE ${OpenCV_LIBS})
