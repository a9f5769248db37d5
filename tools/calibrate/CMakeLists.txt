# obscal_calibrate -- the offline calibration tool (files or ROS 1 bags in, YAML/JSON/launch out).
find_package(yaml-cpp REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
add_executable(obscal_calibrate
  src/main.cpp
  src/calibrate_config.cpp
  src/yaml_config.cpp
  src/input_streams.cpp
  src/replay.cpp
  src/input_document.cpp
  src/summary.cpp)
target_link_libraries(obscal_calibrate PRIVATE obscal::calib obscal::io obscal::output CLI11::CLI11 yaml-cpp)
if(OBSCAL_WITH_ROS)
  target_link_libraries(obscal_calibrate PRIVATE obscal::io_ros)
  target_compile_definitions(obscal_calibrate PRIVATE OBSCAL_HAVE_ROS)
endif()
obscal_set_warnings(obscal_calibrate)
