# Tests of obscal::vision on images rendered by obscal::simulation with a known truth.
obscal_add_test(vision_test
  SOURCES target_detector_test.cpp detection_cache_test.cpp target_renderer_test.cpp
  LIBS obscal::vision obscal::simulation)
