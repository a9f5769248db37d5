# obscal::calib -- the sliding-window calibrator with its observability gate.
add_library(obscal_calib
  src/calibrator.cpp
  src/calibration_gate.cpp
  src/calibration_pin.cpp
  src/cost_functions.cpp
  src/factor.cpp
  src/marginalization.cpp)
add_library(obscal::calib ALIAS obscal_calib)
set_target_properties(obscal_calib PROPERTIES EXPORT_NAME calib POSITION_INDEPENDENT_CODE ON)
target_include_directories(obscal_calib PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(obscal_calib PUBLIC obscal::models obscal::initialization obscal::observability Ceres::ceres)
obscal_set_warnings(obscal_calib)
obscal_export_library(obscal_calib ${CMAKE_CURRENT_SOURCE_DIR}/include)
