# obscal::simulation (ROS-free: analytic motions, sensor streams, TUM, EuRoC IMU CSV and ground-truth
# YAML writers, images of calibration targets),
# obscal::simulation_ros (the ROS 1 bag writer) and the obscal_simulate executable.
find_package(yaml-cpp REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core calib3d imgcodecs)
# GeographicLib is found by cmake/ObscalDependencies.cmake.

add_library(obscal_simulation
  src/motion_type.cpp
  src/motion_model.cpp
  src/motion.cpp
  src/sensor_streams.cpp
  src/stream_drift.cpp
  src/scenario.cpp
  src/tum_writer.cpp
  src/imu_csv_writer.cpp
  src/truth_yaml_writer.cpp
  src/target_texture.cpp
  src/target_renderer.cpp
  src/target_motion.cpp
  src/camera_imu_scenario.cpp
  src/camera_imu_files.cpp
  src/camera_imu_folder_writer.cpp)
add_library(obscal::simulation ALIAS obscal_simulation)
set_target_properties(obscal_simulation PROPERTIES EXPORT_NAME simulation POSITION_INDEPENDENT_CODE ON)
target_include_directories(obscal_simulation PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(obscal_simulation PUBLIC obscal::core obscal::io obscal::models ${OpenCV_LIBS}
  PRIVATE yaml-cpp apriltag::apriltag)
obscal_set_warnings(obscal_simulation)

if(OBSCAL_WITH_ROS)
  add_library(obscal_simulation_ros src/bag_writer.cpp src/camera_bag_writer.cpp)
  add_library(obscal::simulation_ros ALIAS obscal_simulation_ros)
  set_target_properties(obscal_simulation_ros PROPERTIES EXPORT_NAME simulation_ros POSITION_INDEPENDENT_CODE ON)
  # ROS and GeographicLib headers are third-party: SYSTEM keeps their warnings out of ours.
  target_include_directories(obscal_simulation_ros SYSTEM PRIVATE
    ${rosbag_INCLUDE_DIRS} ${nav_msgs_INCLUDE_DIRS} ${geometry_msgs_INCLUDE_DIRS} ${sensor_msgs_INCLUDE_DIRS}
    ${GeographicLib_INCLUDE_DIRS})
  target_link_libraries(obscal_simulation_ros PUBLIC obscal::simulation
    PRIVATE obscal::io_ros ${rosbag_LIBRARIES} ${GeographicLib_LIBRARIES})
  obscal_set_warnings(obscal_simulation_ros)
endif()

add_executable(obscal_simulate app/simulate_main.cpp app/simulate_cli.cpp)
target_link_libraries(obscal_simulate PRIVATE obscal::simulation obscal::cli CLI11::CLI11)
obscal_use_ros(obscal_simulate obscal::simulation_ros)
obscal_set_warnings(obscal_simulate)
