# obscal::core -- Lie groups, Ceres manifolds, stamped trajectories, time types.
add_library(obscal_core
  src/so3.cpp
  src/se3.cpp
  src/se23.cpp
  src/ceres_manifolds.cpp
  src/trajectory.cpp)
add_library(obscal::core ALIAS obscal_core)
set_target_properties(obscal_core PROPERTIES EXPORT_NAME core POSITION_INDEPENDENT_CODE ON)
target_include_directories(obscal_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(obscal_core PUBLIC Eigen3::Eigen Ceres::ceres)
obscal_set_warnings(obscal_core)
obscal_export_library(obscal_core ${CMAKE_CURRENT_SOURCE_DIR}/include)
