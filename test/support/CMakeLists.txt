# The test-support libraries: the simulated data sets with a known truth that the tests and the
# benchmarks both use. Added from the top level whenever tests or benchmarks are built, so that a
# benchmark never needs the test tree (configure with -DOBSCAL_BUILD_TESTS=OFF and it still builds).
# The header-only helpers beside them (random_elements.h, numerical_jacobian.h, shared_data.h,
# run_command.h) come with the include directory.

# obscal_test_support: the calibrator's simulated cases (calibration_data.h) and the drift cases
# with their Cramer-Rao bound (drift_cases.h, drift_bound.h), and the relative-motion hand-eye fit
# (relative_motion_fit.h), the baseline of the drift bench and the reference of the real-data tests.
add_library(obscal_test_support STATIC calibration_data.cpp drift_bound.cpp relative_motion_fit.cpp)
target_include_directories(obscal_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(obscal_test_support PUBLIC obscal::calib obscal::simulation)
obscal_set_warnings(obscal_test_support)

# obscal_test_support_lcm: the same kind of case as a time-ordered list of LCM events (lcm_test_data.h).
if(OBSCAL_WITH_LCM)
  add_library(obscal_test_support_lcm STATIC lcm_test_data.cpp)
  target_include_directories(obscal_test_support_lcm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(obscal_test_support_lcm PUBLIC obscal::lcm obscal::simulation)
  obscal_set_warnings(obscal_test_support_lcm)
endif()
