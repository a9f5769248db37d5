obscal_add_test(calib_test
  SOURCES calibrator_test.cpp cost_functions_test.cpp noise_levels_test.cpp
  LIBS obscal_test_support)
