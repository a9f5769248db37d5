obscal_add_test(calib_test
  SOURCES calibrator_test.cpp cost_functions_test.cpp noise_levels_test.cpp
  LIBS obscal::calib obscal::simulation)

# The drift cases of issue 10 against their Cramer-Rao bound (a few Monte Carlo runs; calib_bench
# runs 100).
obscal_add_test(calib_drift_test
  SOURCES drift_monte_carlo_test.cpp drift_bound.cpp
  LIBS obscal::calib obscal::simulation)
