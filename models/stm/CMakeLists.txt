# obscal::stm -- IMU and SE(3) process models, linearised error dynamics, state transition matrices
# and discrete process noise (docs/derivations.md (D13)-(D20)). See docs/stm.md.
obscal_engine_library(stm
  SOURCES
  src/imu_state.cpp
  src/imu_kinematics.cpp
  src/imu_error_dynamics.cpp
  src/imu_state_transition.cpp
  src/imu_process_noise.cpp
  src/imu_preintegration.cpp
  src/se3_kinematics.cpp
  PUBLIC obscal::core)
