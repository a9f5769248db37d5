# obscal_calibrate -- the offline calibration tool (files or ROS 1 bags in, YAML/JSON/launch out).
find_package(CLI11 CONFIG REQUIRED)
# The options of the offline tool (the calibration options are obscal::cli's), shared with the ROS
# node so that both interpret every option identically.
add_library(obscal_calibrate_config src/calibrate_config.cpp)
add_library(obscal::calibrate_config ALIAS obscal_calibrate_config)
target_include_directories(obscal_calibrate_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(obscal_calibrate_config PUBLIC obscal::cli)
obscal_set_warnings(obscal_calibrate_config)

add_executable(obscal_calibrate
  src/main.cpp
  src/input_streams.cpp
  src/input_document.cpp
  src/target_images.cpp
  src/summary.cpp
  src/report_adapter.cpp
  src/report_alignment.cpp
  src/report_observability.cpp
  src/report_time_offset.cpp)
target_link_libraries(obscal_calibrate PRIVATE obscal::calibrate_config obscal::io_streams obscal::output
                                               obscal::report_estimate obscal::vision)
obscal_set_warnings(obscal_calibrate)
