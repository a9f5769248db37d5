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
option(OBSCAL_BUILD_FUZZERS "Build the libFuzzer targets of test/fuzz (clang; scripts/fuzz.sh)" OFF)
set(OBSCAL_SANITIZE "" CACHE STRING
    "Sanitizers for every target, comma separated: address, undefined (empty: none). A sanitized build \
belongs in a build directory of its own (scripts/test.sh uses build-sanitize).")

if(OBSCAL_SANITIZE)
  string(REPLACE ";" "," OBSCAL_SANITIZE_LIST "${OBSCAL_SANITIZE}")
  string(REPLACE "," ";" obscal_sanitizers "${OBSCAL_SANITIZE_LIST}")
  foreach(sanitizer ${obscal_sanitizers})
    if(NOT sanitizer MATCHES "^(address|undefined)$")
      message(FATAL_ERROR "OBSCAL_SANITIZE: unknown sanitizer '${sanitizer}' (expected address and/or undefined)")
    endif()
  endforeach()
  # Every finding is fatal (no recovery), with a usable stack.
  add_compile_options(-fsanitize=${OBSCAL_SANITIZE_LIST} -fno-sanitize-recover=all -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=${OBSCAL_SANITIZE_LIST})
  message(STATUS "obscal: sanitizers ${OBSCAL_SANITIZE_LIST}")
endif()
if(OBSCAL_BUILD_FUZZERS)
  # Coverage instrumentation for libFuzzer in every target; the fuzz executables add the driver.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(ObscalTargets)
include(ObscalDependencies)

add_subdirectory(core)
add_subdirectory(models)
add_subdirectory(calib)
add_subdirectory(tools)

if(OBSCAL_BUILD_TESTS OR OBSCAL_BUILD_BENCHMARKS)
  add_subdirectory(test/support)  # obscal_test_support: simulated data for tests and benchmarks
endif()

if(OBSCAL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()

if(OBSCAL_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(OBSCAL_BUILD_FUZZERS)
  add_subdirectory(test/fuzz)
endif()

include(ObscalInstall)
