find_package(yaml-cpp REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs imgproc)
obscal_add_test(io_test
  SOURCES decimal_test.cpp pose_files_test.cpp kalibr_imu_config_test.cpp kalibr_target_config_test.cpp
          kalibr_camchain_test.cpp image_decoding_test.cpp
  LIBS obscal::io yaml-cpp opencv_core opencv_imgcodecs opencv_imgproc)
target_compile_definitions(io_test PRIVATE OBSCAL_SHARED_DATA_DIR="${OBSCAL_SHARED_DATA_DIR}")

if(OBSCAL_WITH_ROS)
  obscal_add_test(io_ros_test
    SOURCES bag_reader_test.cpp bag_corruption_test.cpp tf_chain_sampler_test.cpp ros_message_sample_test.cpp
            bag_image_source_test.cpp
    LIBS obscal::io_ros obscal::io_streams opencv_imgcodecs opencv_imgproc ${rosbag_LIBRARIES} ${nav_msgs_LIBRARIES} ${tf2_LIBRARIES} ${GeographicLib_LIBRARIES})
  target_include_directories(io_ros_test SYSTEM PRIVATE ${rosbag_INCLUDE_DIRS} ${nav_msgs_INCLUDE_DIRS}
    ${tf2_INCLUDE_DIRS} ${tf2_msgs_INCLUDE_DIRS} ${geometry_msgs_INCLUDE_DIRS} ${sensor_msgs_INCLUDE_DIRS})
  target_compile_definitions(io_ros_test PRIVATE OBSCAL_SHARED_DATA_DIR="${OBSCAL_SHARED_DATA_DIR}")
endif()

# The input layer (stream_input.h, image_input.h): the IMU loader on EuRoC's file and on a simulated
# bag; the image folder source, opened directly and from one path.
obscal_add_test(io_streams_test
  SOURCES stream_input_test.cpp image_folder_source_test.cpp
  LIBS obscal::io_streams obscal::simulation opencv_imgcodecs)
obscal_use_ros(io_streams_test obscal::simulation_ros)
target_compile_definitions(io_streams_test PRIVATE OBSCAL_SHARED_DATA_DIR="${OBSCAL_SHARED_DATA_DIR}")
