cmake_minimum_required(VERSION 3.16)
project(obscal VERSION 0.1.0 DESCRIPTION "Observability-aware spatiotemporal calibration" LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# Installed libraries find each other in their own directory.
set(CMAKE_INSTALL_RPATH "$ORIGIN")

option(OBSCAL_WITH_ROS "Build the ROS 1 adapters (rosbag reader/writer, node)" ON)
option(OBSCAL_WITH_LCM "Build the LCM adapters (live tool, message types)" ON)
option(OBSCAL_BUILD_TESTS "Build the GoogleTest suites" ON)
option(OBSCAL_BUILD_BENCHMARKS "Build the benchmark executables" ON)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(ObscalTargets)
include(ObscalDependencies)

add_subdirectory(core)
add_subdirectory(models)
add_subdirectory(calib)
add_subdirectory(tools)

if(OBSCAL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()

if(OBSCAL_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

include(ObscalInstall)
