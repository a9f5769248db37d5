# libFuzzer targets for every parser (clang only; configure a build directory of its own with
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DOBSCAL_BUILD_FUZZERS=ON -DOBSCAL_SANITIZE=address,undefined
# as scripts/fuzz.sh does). The corpus seeds are in test/fuzz/corpus/<target>/.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "OBSCAL_BUILD_FUZZERS needs clang (libFuzzer): configure with CXX=clang++")
endif()

function(obscal_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;DEFINITIONS;INCLUDES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE ${ARG_DEFINITIONS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${ARG_INCLUDES})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

obscal_add_fuzzer(fuzz_tum SOURCES fuzz_pose_file.cpp LIBS obscal::io DEFINITIONS OBSCAL_FUZZ_FORMAT=0)
obscal_add_fuzzer(fuzz_euroc SOURCES fuzz_pose_file.cpp LIBS obscal::io DEFINITIONS OBSCAL_FUZZ_FORMAT=1)
obscal_add_fuzzer(fuzz_hand_eye SOURCES fuzz_pose_file.cpp LIBS obscal::io DEFINITIONS OBSCAL_FUZZ_FORMAT=2)
obscal_add_fuzzer(fuzz_positions SOURCES fuzz_pose_file.cpp LIBS obscal::io DEFINITIONS OBSCAL_FUZZ_FORMAT=3)
obscal_add_fuzzer(fuzz_imu SOURCES fuzz_pose_file.cpp LIBS obscal::io DEFINITIONS OBSCAL_FUZZ_FORMAT=4)
obscal_add_fuzzer(fuzz_kalibr_imu_config SOURCES fuzz_kalibr_imu_config.cpp LIBS obscal::io)
obscal_add_fuzzer(fuzz_kalibr_target_config SOURCES fuzz_kalibr_target_config.cpp LIBS obscal::io)
obscal_add_fuzzer(fuzz_kalibr_camchain SOURCES fuzz_kalibr_camchain.cpp LIBS obscal::io)
# The config reader alone (not the calibrator the rest of obscal::cli needs).
find_package(yaml-cpp REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
obscal_add_fuzzer(fuzz_yaml_config SOURCES fuzz_yaml_config.cpp ${PROJECT_SOURCE_DIR}/tools/cli/src/yaml_config.cpp
                  ${PROJECT_SOURCE_DIR}/tools/cli/src/deprecated_option.cpp
                  LIBS obscal::io yaml-cpp CLI11::CLI11 INCLUDES ${PROJECT_SOURCE_DIR}/tools/cli/include)
if(TARGET obscal_io_ros)
  obscal_add_fuzzer(fuzz_bag SOURCES fuzz_bag.cpp LIBS obscal::io_ros)
endif()
if(TARGET obscal_lcm_types)
  obscal_add_fuzzer(fuzz_lcm_decode SOURCES fuzz_lcm_decode.cpp LIBS obscal::lcm_types
                    INCLUDES ${PROJECT_SOURCE_DIR}/tools/lcm/include)
endif()
