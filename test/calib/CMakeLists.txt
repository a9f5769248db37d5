obscal_add_test(calib_test
  SOURCES calibrator_test.cpp cost_functions_test.cpp imu_cost_functions_test.cpp noise_levels_test.cpp calibration_gate_test.cpp planar_drift_gate_test.cpp
  LIBS obscal_test_support obscal::output)

# Marginalisation is internal to the calibrator (its src/ detail header), tested on its own here.
obscal_add_test(marginalization_test
  SOURCES marginalization_test.cpp
  LIBS obscal::calib)
target_include_directories(marginalization_test PRIVATE ${PROJECT_SOURCE_DIR}/calib/calibrator/src)

# The drift cases of issue 10 against their Cramer-Rao bound (a few Monte Carlo runs; calib_bench
# runs 100).
obscal_add_test(calib_drift_test
  SOURCES drift_monte_carlo_test.cpp
  LIBS obscal_test_support)
