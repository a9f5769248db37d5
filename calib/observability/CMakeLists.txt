# obscal::observability -- observability matrices of the sensor configurations, rank and nullspace
# with a unit-aware criterion, Schur-complement marginals onto the calibration, motion classes and
# the explanation of every null direction. See docs/observability.md.
add_library(obscal_observability
  src/parameters.cpp
  src/observability_system.cpp
  src/motion_sample.cpp
  src/pose_sensor_systems.cpp
  src/observability_analysis.cpp
  src/motion_classes.cpp
  src/null_directions.cpp
  src/vins_system.cpp
  src/vins_null_directions.cpp
  src/degeneracy_check.cpp)
add_library(obscal::observability ALIAS obscal_observability)
set_target_properties(obscal_observability PROPERTIES EXPORT_NAME observability POSITION_INDEPENDENT_CODE ON)
target_include_directories(obscal_observability PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(obscal_observability PUBLIC obscal::core obscal::models obscal::stm Eigen3::Eigen)
obscal_set_warnings(obscal_observability)
obscal_export_library(obscal_observability ${CMAKE_CURRENT_SOURCE_DIR}/include)
