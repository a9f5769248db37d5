obscal_add_test(models_test
  SOURCES global_pose_test.cpp
  LIBS obscal::models)
