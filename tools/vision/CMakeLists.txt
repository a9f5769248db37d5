# obscal::vision -- calibration target detection in images (AprilGrid through libapriltag,
# checkerboards through OpenCV) and the detection cache.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d)
add_library(obscal_vision
  src/target_detector.cpp
  src/aprilgrid_finder.cpp
  src/checkerboard_finder.cpp
  src/corner_refinement.cpp
  src/detection_summary.cpp
  src/detection_cache.cpp)
add_library(obscal::vision ALIAS obscal_vision)
set_target_properties(obscal_vision PROPERTIES EXPORT_NAME vision POSITION_INDEPENDENT_CODE ON)
target_include_directories(obscal_vision PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(obscal_vision PUBLIC obscal::models obscal::io ${OpenCV_LIBS} PRIVATE apriltag::apriltag)
# The detection cache's fingerprint names the library version a detection was made with.
target_compile_definitions(obscal_vision PRIVATE OBSCAL_APRILTAG_VERSION="${apriltag_VERSION}")
obscal_set_warnings(obscal_vision)
