# obscal_ros_node -- the ROS 1 node: a thin adapter over obscal::Calibrator (docs/ros.md).
# topic_tools (ShapeShifter: subscribe without knowing the message type) and std_msgs are found by
# cmake/ObscalDependencies.cmake.
# The node's target detection worker (ROS-free), a library of its own for its unit test.
find_package(Threads REQUIRED)
add_library(obscal_ros_target_detection STATIC src/target_detection_worker.cpp)
target_include_directories(obscal_ros_target_detection PUBLIC src)
target_link_libraries(obscal_ros_target_detection PUBLIC obscal::vision obscal::io Threads::Threads)
obscal_set_warnings(obscal_ros_target_detection)

add_executable(obscal_ros_node
  src/main.cpp
  src/node_parameters.cpp
  src/stream_converter.cpp
  src/diagnostics.cpp
  src/calibration_node.cpp)
target_include_directories(obscal_ros_node PRIVATE src)
target_include_directories(obscal_ros_node SYSTEM PRIVATE
  ${roscpp_INCLUDE_DIRS} ${tf2_INCLUDE_DIRS} ${tf2_ros_INCLUDE_DIRS} ${tf2_msgs_INCLUDE_DIRS}
  ${topic_tools_INCLUDE_DIRS} ${std_msgs_INCLUDE_DIRS} ${nav_msgs_INCLUDE_DIRS} ${geometry_msgs_INCLUDE_DIRS}
  ${sensor_msgs_INCLUDE_DIRS} ${diagnostic_msgs_INCLUDE_DIRS})
target_link_libraries(obscal_ros_node PRIVATE obscal::calibrate_config obscal::io_ros obscal_ros_target_detection
  obscal::output obscal::report_live
  ${roscpp_LIBRARIES} ${tf2_LIBRARIES} ${tf2_ros_LIBRARIES} ${topic_tools_LIBRARIES} ${GeographicLib_LIBRARIES})
obscal_set_warnings(obscal_ros_node)

# A ROS package view of the build tree (package.xml, the node, the launch files), so that
# `ROS_PACKAGE_PATH=<build>/ros_package roslaunch obscal replay.launch ...` finds `obscal_ros_node`.
set(OBSCAL_ROS_PACKAGE_DIR ${CMAKE_BINARY_DIR}/ros_package/obscal)
configure_file(package.xml.in ${OBSCAL_ROS_PACKAGE_DIR}/package.xml @ONLY)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/launch ${OBSCAL_ROS_PACKAGE_DIR}/launch SYMBOLIC)
add_custom_command(TARGET obscal_ros_node POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE:obscal_ros_node> ${OBSCAL_ROS_PACKAGE_DIR}/obscal_ros_node)
set(OBSCAL_ROS_PACKAGE_DIR ${OBSCAL_ROS_PACKAGE_DIR} PARENT_SCOPE)

# Installed in the catkin layout, where roslaunch looks for package "obscal".
install(TARGETS obscal_ros_node RUNTIME DESTINATION ${CMAKE_INSTALL_LIBDIR}/obscal)
install(FILES ${OBSCAL_ROS_PACKAGE_DIR}/package.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/obscal)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/launch/ DESTINATION ${CMAKE_INSTALL_DATADIR}/obscal/launch)
