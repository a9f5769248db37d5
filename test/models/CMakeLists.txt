# OpenCV is the reference the camera model's closed forms are checked against.
find_package(OpenCV 4 REQUIRED COMPONENTS core calib3d)
obscal_add_test(models_test
  SOURCES global_pose_test.cpp pinhole_camera_test.cpp camera_projection_test.cpp relative_pose_test.cpp calibration_target_test.cpp
  LIBS obscal::models ${OpenCV_LIBS})
