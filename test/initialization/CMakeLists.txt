obscal_add_test(initialization_test
  SOURCES time_offset_test.cpp time_offset_robustness_test.cpp extrinsic_rotation_test.cpp alignment_test.cpp target_pose_test.cpp
  LIBS obscal::initialization)
