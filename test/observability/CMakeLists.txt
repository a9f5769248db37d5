obscal_add_test(observability_test
  SOURCES table1_test.cpp
  LIBS obscal::observability)
