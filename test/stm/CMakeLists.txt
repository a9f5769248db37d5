obscal_add_test(stm_test
  SOURCES imu_kinematics_test.cpp imu_error_dynamics_test.cpp imu_state_transition_test.cpp
          imu_process_noise_test.cpp imu_preintegration_test.cpp se3_kinematics_test.cpp
  LIBS obscal::stm)
