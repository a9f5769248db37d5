# obscal::io -- trajectory, position and IMU file readers, the Kalibr file readers and writers (IMU
# noise, target, camchain) and the image folder source (ROS-free),
# and obscal::io_ros, the rosbag reader and the TF frame-pair sampler it shares with the ROS node
# (ROS adapter).
find_package(yaml-cpp REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs imgproc)
add_library(obscal_io
  src/atomic_file.cpp
  src/printable_text.cpp
  src/decimal.cpp
  src/text_table.cpp
  src/pose_files.cpp
  src/imu_files.cpp
  src/stamp_field.cpp
  src/yaml_input.cpp
  src/kalibr_imu_config.cpp
  src/kalibr_target_config.cpp
  src/kalibr_camchain.cpp
  src/image_decoding.cpp
  src/image_folder_source.cpp)
add_library(obscal::io ALIAS obscal_io)
set_target_properties(obscal_io PROPERTIES EXPORT_NAME io POSITION_INDEPENDENT_CODE ON)
target_include_directories(obscal_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(obscal_io PUBLIC obscal::core obscal::models opencv_core PRIVATE yaml-cpp opencv_imgcodecs opencv_imgproc)
target_include_directories(obscal_io SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
obscal_set_warnings(obscal_io)

if(OBSCAL_WITH_ROS)
  add_library(obscal_io_ros src/bag_topics.cpp src/bag_reader.cpp src/bag_validation.cpp src/tf_chain_sampler.cpp
    src/bag_image_source.cpp)
  add_library(obscal::io_ros ALIAS obscal_io_ros)
  target_include_directories(obscal_io_ros SYSTEM PRIVATE
    ${rosbag_INCLUDE_DIRS} ${tf2_INCLUDE_DIRS} ${tf2_msgs_INCLUDE_DIRS} ${nav_msgs_INCLUDE_DIRS}
    ${geometry_msgs_INCLUDE_DIRS} ${sensor_msgs_INCLUDE_DIRS})
  target_link_libraries(obscal_io_ros PUBLIC obscal::io obscal::models
    PRIVATE ${rosbag_LIBRARIES} ${tf2_LIBRARIES} ${GeographicLib_LIBRARIES} bz2 roslz4)
  obscal_set_warnings(obscal_io_ros)
endif()

# obscal::io_streams -- loading one pose or position stream from a file or a bag topic
# (stream_input.h) and opening images from a folder or a bag topic (image_input.h): the input layer
# obscal_calibrate and obscal_degeneracy share. Reads bags when built with OBSCAL_WITH_ROS.
add_library(obscal_io_streams src/stream_input.cpp src/image_input.cpp)
add_library(obscal::io_streams ALIAS obscal_io_streams)
set_target_properties(obscal_io_streams PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(obscal_io_streams PUBLIC obscal::io obscal::models)
obscal_use_ros(obscal_io_streams obscal::io_ros)
obscal_set_warnings(obscal_io_streams)
