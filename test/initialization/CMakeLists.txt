obscal_add_test(initialization_test
  SOURCES time_offset_test.cpp
  LIBS obscal::initialization)
