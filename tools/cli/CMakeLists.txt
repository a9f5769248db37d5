# obscal::cli -- the command-line vocabulary the tools share (docs/naming.md, "Command line"): the
# shared options bound to the engine's option structs (their only source of defaults), the
# calibration options of the calibrating tools, deprecated spellings, and the YAML --config file.
# Its own library, not part of obscal::io (file readers, free of the engine) nor obscal::output
# (result documents): it is what links CLI11 to the engine's option structs, and nothing else.
find_package(yaml-cpp REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
add_library(obscal_cli
  src/shared_options.cpp
  src/calibration_settings.cpp
  src/deprecated_option.cpp
  src/imu_noise_file.cpp
  src/yaml_config.cpp)
add_library(obscal::cli ALIAS obscal_cli)
target_include_directories(obscal_cli PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(obscal_cli PUBLIC obscal::calib CLI11::CLI11 PRIVATE yaml-cpp obscal::io)
obscal_set_warnings(obscal_cli)
