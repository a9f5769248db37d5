# Tests of obscal::vision on images rendered by obscal::simulation with a known truth.
obscal_add_test(vision_test
  SOURCES target_detector_test.cpp
  LIBS obscal::vision obscal::simulation)
