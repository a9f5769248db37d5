# obscal::stm -- IMU and SE(3) process models, linearised error dynamics, state transition matrices
# and discrete process noise (seed section 1). See docs/stm.md.
add_library(obscal_stm
  src/imu_state.cpp
  src/imu_kinematics.cpp
  src/imu_error_dynamics.cpp
  src/imu_state_transition.cpp
  src/imu_process_noise.cpp
  src/se3_kinematics.cpp)
add_library(obscal::stm ALIAS obscal_stm)
set_target_properties(obscal_stm PROPERTIES EXPORT_NAME stm POSITION_INDEPENDENT_CODE ON)
target_include_directories(obscal_stm PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(obscal_stm PUBLIC obscal::core)
obscal_set_warnings(obscal_stm)
obscal_export_library(obscal_stm ${CMAKE_CURRENT_SOURCE_DIR}/include)
