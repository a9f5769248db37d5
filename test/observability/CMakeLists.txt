obscal_add_test(observability_test
  SOURCES table1_test.cpp motion_classes_test.cpp vins_test.cpp
  LIBS obscal::observability obscal::stm)
