# obscal::lcm -- the LCM adapter (message types, conversion, the live node) and obscal_lcm_live.
# The C++ message headers are generated from types/*.lcm by lcm-gen at build time, into the build
# tree (never committed), so the .lcm files are the one definition; patch_generated.cmake then adds
# the string-length check lcm-gen's decoders lack.
find_package(CLI11 CONFIG REQUIRED)

set(OBSCAL_LCM_TYPES
  pose_with_covariance_t position_with_covariance_t imu_with_covariance_t parameter_status_t message_counts_t
  calibration_status_t)
set(OBSCAL_LCM_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(lcm_sources "")
set(lcm_headers "")
foreach(type ${OBSCAL_LCM_TYPES})
  list(APPEND lcm_sources ${CMAKE_CURRENT_SOURCE_DIR}/types/${type}.lcm)
  list(APPEND lcm_headers ${OBSCAL_LCM_GENERATED_DIR}/obscal_lcm/${type}.hpp)
endforeach()
add_custom_command(
  OUTPUT ${lcm_headers}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${OBSCAL_LCM_GENERATED_DIR}
  COMMAND ${LCM_GEN_EXECUTABLE} --cpp --cpp-std c++11 --cpp-hpath ${OBSCAL_LCM_GENERATED_DIR} ${lcm_sources}
  COMMAND ${CMAKE_COMMAND} -DHEADER=${OBSCAL_LCM_GENERATED_DIR}/obscal_lcm/pose_with_covariance_t.hpp -P ${CMAKE_CURRENT_SOURCE_DIR}/patch_generated.cmake
  COMMAND ${CMAKE_COMMAND} -DHEADER=${OBSCAL_LCM_GENERATED_DIR}/obscal_lcm/position_with_covariance_t.hpp -P ${CMAKE_CURRENT_SOURCE_DIR}/patch_generated.cmake
  COMMAND ${CMAKE_COMMAND} -DHEADER=${OBSCAL_LCM_GENERATED_DIR}/obscal_lcm/imu_with_covariance_t.hpp -P ${CMAKE_CURRENT_SOURCE_DIR}/patch_generated.cmake
  COMMAND ${CMAKE_COMMAND} -DHEADER=${OBSCAL_LCM_GENERATED_DIR}/obscal_lcm/parameter_status_t.hpp -P ${CMAKE_CURRENT_SOURCE_DIR}/patch_generated.cmake
  COMMAND ${CMAKE_COMMAND} -DHEADER=${OBSCAL_LCM_GENERATED_DIR}/obscal_lcm/message_counts_t.hpp -P ${CMAKE_CURRENT_SOURCE_DIR}/patch_generated.cmake
  COMMAND ${CMAKE_COMMAND} -DHEADER=${OBSCAL_LCM_GENERATED_DIR}/obscal_lcm/calibration_status_t.hpp -P ${CMAKE_CURRENT_SOURCE_DIR}/patch_generated.cmake
  DEPENDS ${lcm_sources} ${CMAKE_CURRENT_SOURCE_DIR}/patch_generated.cmake
  COMMENT "lcm-gen: obscal_lcm message types"
  VERBATIM)
add_custom_target(obscal_lcm_types_gen DEPENDS ${lcm_headers})

# The generated types alone (header-only), for publishers that need no calibrator.
add_library(obscal_lcm_types INTERFACE)
add_library(obscal::lcm_types ALIAS obscal_lcm_types)
add_dependencies(obscal_lcm_types obscal_lcm_types_gen)
# SYSTEM: generated code is not held to the project's warnings.
target_include_directories(obscal_lcm_types SYSTEM INTERFACE $<BUILD_INTERFACE:${OBSCAL_LCM_GENERATED_DIR}>)
target_link_libraries(obscal_lcm_types INTERFACE PkgConfig::LCM)

add_library(obscal_lcm src/message_conversion.cpp src/live_node.cpp)
add_library(obscal::lcm ALIAS obscal_lcm)
target_include_directories(obscal_lcm PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(obscal_lcm PUBLIC obscal::lcm_types obscal::calib obscal::output)
obscal_set_warnings(obscal_lcm)

add_executable(obscal_lcm_live app/live_main.cpp app/live_config.cpp)
target_link_libraries(obscal_lcm_live PRIVATE obscal::lcm obscal::io obscal::cli obscal::report_live)
obscal_set_warnings(obscal_lcm_live)
