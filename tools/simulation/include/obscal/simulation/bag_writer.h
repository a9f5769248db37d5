// ROS 1 bag of a simulated data set (target obscal::simulation_ros; this header includes no ROS
// header, so callers stay ROS-free).
//
// Messages, each stamped (header and bag time) with its sample's own clock (body time for local
// poses and IMU, c time for global poses and positions):
//   local_pose_topic       nav_msgs/Odometry      frame world_frame -> body_frame, pose T_ab, twist the
//                                                 true body velocities (omega_ba_b, v_ba_b) in body_frame,
//                                                 pose covariance diag(position^2, rotation^2) (ROS order)
//   global_pose_topic      geometry_msgs/PoseStamped  T_ac in world_frame
//   global_position_topic  sensor_msgs/NavSatFix  r_ca_a (a = ENU at the origin) converted with
//                                                 GeographicLib::LocalCartesian (WGS84); status STATUS_FIX,
//                                                 service GPS, covariance diag(sigma^2) DIAGONAL_KNOWN
//   imu_topic              sensor_msgs/Imu        gyro, accel in body_frame; orientation unknown
//                                                 (orientation_covariance[0] = -1); diagonal covariances of
//                                                 the discrete white noise
// An empty topic name skips that stream. Written atomically; throws obscal::Error on I/O failure
// and InvalidArgument if a stamp is below ros::TIME_MIN (non-positive).
#pragma once

#include <string>

#include "obscal/simulation/scenario.h"

namespace obscal {
namespace simulation {

struct BagTopics {
  std::string local_pose_topic = "/odom";
  std::string global_pose_topic = "/global/pose";
  std::string global_position_topic = "/gps/fix";
  std::string imu_topic = "/imu";
  std::string world_frame = "world";
  std::string body_frame = "base_link";
  std::string sensor_frame = "sensor";
};

void writeBag(const std::string& path, const Scenario& scenario, const SimulatedData& data,
              const BagTopics& topics = BagTopics());

}  // namespace simulation
}  // namespace obscal
