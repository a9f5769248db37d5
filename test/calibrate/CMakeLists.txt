# End-to-end tests of obscal_calibrate: simulated data in every input type, bad inputs, config
# files, determinism, and real recorded data from ../shared/data. Bags need the ROS build.
if(OBSCAL_WITH_ROS)
  # Imported targets are directory-scoped: find what the tests use themselves.
  find_package(nlohmann_json 3 REQUIRED)
  find_package(yaml-cpp REQUIRED)
  obscal_add_test(calibrate_cli_test
    SOURCES process_directory.cpp file_writers.cpp extra_topics_bag.cpp simulated_data_set.cpp
            simulated_inputs_test.cpp degenerate_motion_test.cpp bad_input_test.cpp config_and_determinism_test.cpp
            real_data_test.cpp hardening_test.cpp imu_body_test.cpp
    LIBS obscal::simulation_ros obscal::io_ros obscal_test_support ${rosbag_LIBRARIES} ${tf2_msgs_LIBRARIES} nlohmann_json::nlohmann_json yaml-cpp)
  target_include_directories(calibrate_cli_test SYSTEM PRIVATE
    ${rosbag_INCLUDE_DIRS} ${geometry_msgs_INCLUDE_DIRS} ${sensor_msgs_INCLUDE_DIRS} ${tf2_msgs_INCLUDE_DIRS})
  add_dependencies(calibrate_cli_test obscal_calibrate obscal_simulate obscal_degeneracy)
  target_compile_definitions(calibrate_cli_test PRIVATE
    OBSCAL_CALIBRATE_EXE="$<TARGET_FILE:obscal_calibrate>"
    OBSCAL_SIMULATE_EXE="$<TARGET_FILE:obscal_simulate>"
    OBSCAL_DEGENERACY_EXE="$<TARGET_FILE:obscal_degeneracy>"
    OBSCAL_SHARED_DATA_DIR="${OBSCAL_SHARED_DATA_DIR}")

  # The time offset through obscal_calibrate on simulated phone streams (TUM files); the stream
  # generator is the initialization tests'.
  obscal_add_test(time_offset_cli_test
    SOURCES process_directory.cpp time_offset_cli_test.cpp
    LIBS obscal::core nlohmann_json::nlohmann_json)
  add_dependencies(time_offset_cli_test obscal_calibrate)
  target_compile_definitions(time_offset_cli_test PRIVATE OBSCAL_CALIBRATE_EXE="$<TARGET_FILE:obscal_calibrate>")
endif()

# obscal_calibrate --images on rendered target images in Kalibr's folder layout (obscal::simulation's
# camera-IMU recording; no ROS needed).
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs)
obscal_add_test(calibrate_camera_test
  SOURCES process_directory.cpp camera_imu_cli_test.cpp
  LIBS obscal::simulation obscal::io opencv_imgcodecs nlohmann_json::nlohmann_json)
add_dependencies(calibrate_camera_test obscal_calibrate)
target_compile_definitions(calibrate_camera_test PRIVATE OBSCAL_CALIBRATE_EXE="$<TARGET_FILE:obscal_calibrate>")
