obscal_add_test(observability_test
  SOURCES table1_test.cpp motion_classes_test.cpp vins_test.cpp weak_observability_test.cpp seed_vectors_test.cpp
          odometry_noise_test.cpp
  LIBS obscal::observability obscal::stm)

# The IMU configurations D, E, F on the simulator's motions (Table 2).
obscal_add_test(imu_gate_test
  SOURCES imu_gate_test.cpp imu_gate_estimated_test.cpp
  LIBS obscal::observability obscal::stm obscal::simulation)

# End-to-end tests of the checker executable (needs the ROS build for the bag test).
if(OBSCAL_WITH_ROS)
  find_package(nlohmann_json 3 REQUIRED)
  obscal_add_test(degeneracy_cli_test
    SOURCES degeneracy_cli_test.cpp
    LIBS obscal::observability nlohmann_json::nlohmann_json)
  add_dependencies(degeneracy_cli_test obscal_degeneracy)
  target_compile_definitions(degeneracy_cli_test PRIVATE
    OBSCAL_DEGENERACY_EXE="$<TARGET_FILE:obscal_degeneracy>"
    OBSCAL_SHARED_DATA_DIR="${OBSCAL_SHARED_DATA_DIR}")
endif()

# The car drive of issue 10: the check with odometry noise against the calibrator's own posterior.
obscal_add_test(car_drive_test
  SOURCES car_drive_test.cpp
  LIBS obscal::observability obscal::calib)
