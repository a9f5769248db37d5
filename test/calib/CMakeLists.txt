obscal_add_test(calib_test
  SOURCES calibrator_test.cpp cost_functions_test.cpp imu_cost_functions_test.cpp target_corners_cost_test.cpp reprojection_statistics_test.cpp noise_levels_test.cpp calibration_gate_test.cpp planar_drift_gate_test.cpp world_origin_test.cpp
  LIBS obscal_test_support obscal::output)

# The IMU as the body sensor (issue 12).
obscal_add_test(imu_calibrator_test
  SOURCES imu_calibrator_test.cpp
  LIBS obscal_test_support obscal::output)
# A camera against a calibration target (issue 14).
obscal_add_test(camera_imu_calibrator_test
  SOURCES camera_imu_calibrator_test.cpp
  LIBS obscal_test_support obscal::output)
obscal_add_test(imu_real_data_test
  SOURCES imu_real_data_test.cpp
  LIBS obscal_test_support obscal::io obscal::io_streams obscal::output)
target_compile_definitions(imu_real_data_test PRIVATE OBSCAL_SHARED_DATA_DIR="${OBSCAL_SHARED_DATA_DIR}")

# Marginalisation, the translation frame and the odometry walk's covariance are internal to the calibrator (its src/ detail
# headers), tested on their own here.
obscal_add_test(marginalization_test
  SOURCES marginalization_test.cpp
  LIBS obscal::calib)
target_include_directories(marginalization_test PRIVATE ${PROJECT_SOURCE_DIR}/calib/calibrator/src)
obscal_add_test(translation_frame_test
  SOURCES translation_frame_test.cpp
  LIBS obscal::calib)
target_include_directories(translation_frame_test PRIVATE ${PROJECT_SOURCE_DIR}/calib/calibrator/src)
obscal_add_test(odometry_walk_test
  SOURCES odometry_walk_test.cpp
  LIBS obscal::calib)
target_include_directories(odometry_walk_test PRIVATE ${PROJECT_SOURCE_DIR}/calib/calibrator/src)

# The drift cases of issue 10 against their Cramer-Rao bound (a few Monte Carlo runs; calib_bench
# runs 100), and the translation frame's decision on them.
obscal_add_test(calib_drift_test
  SOURCES drift_monte_carlo_test.cpp translation_frame_decision_test.cpp
  LIBS obscal_test_support)
