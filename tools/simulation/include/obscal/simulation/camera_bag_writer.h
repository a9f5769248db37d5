// A camera-IMU recording (camera_imu_scenario.h) as a ROS 1 bag, the input of
// kalibr_calibrate_imu_camera and of io/bag_image_source.h (target obscal::simulation_ros; this
// header includes no ROS header).
//
// Messages, header stamp = bag time = the sample's own clock:
//   topics.imu_topic    sensor_msgs/Imu    every IMU sample (body time), frame "imu0", as bag_writer.h
//   topics.image_topic  sensor_msgs/Image  every frame (c time), encoding mono8, frame "cam0",
//                                          step = width; rendered and written one at a time
// Contract: progress(done, total) after each frame, when given. Written atomically (atomic_file.h):
// the bag is complete or absent. Throws obscal::Error on I/O failure, InvalidArgument for an empty
// topic name or a stamp below ros::TIME_MIN.
#pragma once

#include <string>

#include "obscal/simulation/camera_imu_files.h"
#include "obscal/simulation/camera_imu_folder_writer.h"
#include "obscal/simulation/camera_imu_scenario.h"

namespace obscal {
namespace simulation {

void writeCameraImuBag(const std::string& path, const CameraImuRecording& recording,
                       const CameraImuTopics& topics = {}, const ProgressCallback& progress = {});

}  // namespace simulation
}  // namespace obscal
