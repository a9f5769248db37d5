# obscal::models -- measurement models with analytic Jacobians and noise covariances.
find_package(OpenCV 4 REQUIRED COMPONENTS core calib3d)
add_library(obscal_models
  src/global_pose.cpp
  src/global_position.cpp
  src/landmark_in_camera.cpp
  src/pinhole_camera.cpp
  src/camera_projection.cpp
  src/relative_pose.cpp)
add_library(obscal::models ALIAS obscal_models)
set_target_properties(obscal_models PROPERTIES EXPORT_NAME models POSITION_INDEPENDENT_CODE ON)
target_include_directories(obscal_models PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(obscal_models PUBLIC obscal::core PRIVATE ${OpenCV_LIBS})
obscal_set_warnings(obscal_models)
obscal_export_library(obscal_models ${CMAKE_CURRENT_SOURCE_DIR}/include)
