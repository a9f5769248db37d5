# obscal_ros_node end to end: own roscore on loopback, simulated bags, rosbag play, the node,
# roslaunch of launch/obscal_replay.launch; a bag of IMU configuration F written by the test
# (imu_odometry_bag.h) and obscal_calibrate on the same bag. Each test starts its own master (~20 s each).
find_package(yaml-cpp REQUIRED)
add_executable(ros_node_test ros_node_test.cpp child_process.cpp imu_odometry_bag.cpp)
target_include_directories(ros_node_test SYSTEM PRIVATE
  ${roscpp_INCLUDE_DIRS} ${tf2_msgs_INCLUDE_DIRS} ${diagnostic_msgs_INCLUDE_DIRS} ${geometry_msgs_INCLUDE_DIRS}
  ${rosbag_INCLUDE_DIRS} ${nav_msgs_INCLUDE_DIRS} ${sensor_msgs_INCLUDE_DIRS})
target_link_libraries(ros_node_test PRIVATE obscal_test_support obscal::io_ros ${rosbag_LIBRARIES} ${roscpp_LIBRARIES}
  yaml-cpp Eigen3::Eigen GTest::gtest GTest::gtest_main)
target_compile_definitions(ros_node_test PRIVATE
  OBSCAL_ROS_NODE_EXE="$<TARGET_FILE:obscal_ros_node>"
  OBSCAL_SIMULATE_EXE="$<TARGET_FILE:obscal_simulate>"
  OBSCAL_CALIBRATE_EXE="$<TARGET_FILE:obscal_calibrate>"
  OBSCAL_ROS_PACKAGE_PARENT="${CMAKE_BINARY_DIR}/ros_package")
add_dependencies(ros_node_test obscal_ros_node obscal_simulate obscal_calibrate)
obscal_set_warnings(ros_node_test)
gtest_discover_tests(ros_node_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 90 RUN_SERIAL TRUE LABELS ros)

# The node's detection worker alone (no ROS master): queue, order, errors, on blank and rendered images.
add_executable(ros_target_detection_worker_test target_detection_worker_test.cpp)
target_link_libraries(ros_target_detection_worker_test PRIVATE obscal_ros_target_detection obscal::simulation
  GTest::gtest GTest::gtest_main)
obscal_set_warnings(ros_target_detection_worker_test)
gtest_discover_tests(ros_target_detection_worker_test DISCOVERY_TIMEOUT 60)
