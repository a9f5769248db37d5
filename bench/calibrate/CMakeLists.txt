# calibrate_bench: end-to-end wall time of obscal_calibrate on a 10-minute simulated bag against
# the time to merely read the same topics with the rosbag API. A benchmark, not a test: run the
# Release build; it prints the numbers.
if(OBSCAL_WITH_ROS)
  add_executable(calibrate_bench calibrate_bench.cpp)
  target_include_directories(calibrate_bench SYSTEM PRIVATE
    ${rosbag_INCLUDE_DIRS} ${nav_msgs_INCLUDE_DIRS} ${geometry_msgs_INCLUDE_DIRS} ${sensor_msgs_INCLUDE_DIRS})
  target_link_libraries(calibrate_bench PRIVATE obscal::simulation_ros ${rosbag_LIBRARIES})
  target_compile_definitions(calibrate_bench PRIVATE OBSCAL_CALIBRATE_EXE="$<TARGET_FILE:obscal_calibrate>")
  add_dependencies(calibrate_bench obscal_calibrate)
  obscal_set_warnings(calibrate_bench)
endif()
