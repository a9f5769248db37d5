# obscal::initialization -- initial values for the calibrator without user input: time offset by
# cross-correlation, extrinsic rotation by hand-eye alignment, world alignment and lever arm by
# least squares. ROS-free; Eigen only (the SVD fits are a few lines, so no OpenCV).
add_library(obscal_initialization
  src/lag_search.cpp
  src/time_offset.cpp
  src/nearest_rotation.cpp
  src/extrinsic_rotation.cpp
  src/lever_arm.cpp
  src/alignment.cpp)
add_library(obscal::initialization ALIAS obscal_initialization)
set_target_properties(obscal_initialization PROPERTIES EXPORT_NAME initialization POSITION_INDEPENDENT_CODE ON)
target_include_directories(obscal_initialization PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(obscal_initialization PUBLIC obscal::core Eigen3::Eigen)
obscal_set_warnings(obscal_initialization)
obscal_export_library(obscal_initialization ${CMAKE_CURRENT_SOURCE_DIR}/include)
