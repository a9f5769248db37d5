obscal_add_test(models_test
  SOURCES global_pose_test.cpp pinhole_camera_test.cpp camera_projection_test.cpp relative_pose_test.cpp calibration_target_test.cpp
  LIBS obscal::models)
