# Tests of obscal::simulation, its bag writer and obscal_simulate.
# Imported targets are directory-scoped: find what the tests use themselves.
find_package(yaml-cpp REQUIRED)
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)

obscal_add_test(simulation_test
  SOURCES motion_constraints_test.cpp motion_derivatives_test.cpp sensor_streams_test.cpp stream_drift_test.cpp
          writers_test.cpp
          simulate_cli_test.cpp ${PROJECT_SOURCE_DIR}/tools/simulation/app/simulate_cli.cpp
  LIBS obscal::simulation obscal::cli yaml-cpp)
# simulate_cli.cpp: the tool's option parsing, so a test can build the scenario the tool simulates.
target_include_directories(simulation_test PRIVATE ${PROJECT_SOURCE_DIR}/tools/simulation/app)
target_compile_definitions(simulation_test PRIVATE OBSCAL_SIMULATE_EXECUTABLE="$<TARGET_FILE:obscal_simulate>")
add_dependencies(simulation_test obscal_simulate)

# Camera-IMU recordings: rendering, detection of the rendered frames, the folder writer.
obscal_add_test(simulation_camera_test
  SOURCES camera_imu_test.cpp camera_imu_folder_test.cpp
  LIBS obscal::simulation obscal::vision obscal::stm yaml-cpp)

if(OBSCAL_WITH_ROS)
  obscal_add_test(simulation_ros_test
    SOURCES bag_writer_test.cpp camera_bag_writer_test.cpp
    LIBS obscal::simulation_ros obscal::io_ros ${rosbag_LIBRARIES} ${GeographicLib_LIBRARIES})
  target_include_directories(simulation_ros_test SYSTEM PRIVATE
    ${rosbag_INCLUDE_DIRS} ${nav_msgs_INCLUDE_DIRS} ${geometry_msgs_INCLUDE_DIRS} ${sensor_msgs_INCLUDE_DIRS}
    ${GeographicLib_INCLUDE_DIRS})
endif()
