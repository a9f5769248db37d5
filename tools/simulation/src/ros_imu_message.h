// The sensor_msgs/Imu of one simulated IMU sample, shared by the bag writers (ROS-only header).
#pragma once

#include <geometry_msgs/Vector3.h>
#include <sensor_msgs/Imu.h>

#include <cmath>
#include <string>

#include "obscal/io/ros_message_conversion.h"
#include "obscal/simulation/sensor_streams.h"

namespace obscal {
namespace simulation {
namespace detail {

inline geometry_msgs::Vector3 vectorMessage(const Eigen::Vector3d& v) {
  geometry_msgs::Vector3 m;
  m.x = v.x();
  m.y = v.y();
  m.z = v.z();
  return m;
}

// Diagonal sigma^2 of a row-major 3 x 3 covariance.
template <std::size_t N>
void setDiagonal3(boost::array<double, N>& covariance, const Eigen::Vector3d& sigma) {
  for (int i = 0; i < 3; ++i) covariance[static_cast<std::size_t>(4 * i)] = sigma[i] * sigma[i];
}

// Gyro and specific force in `frame`, orientation unknown (orientation_covariance[0] = -1, the ROS
// convention), diagonal covariances of the discrete white noise density / sqrt(dt).
inline sensor_msgs::Imu imuMessage(const ImuSample& sample, const ImuStreamOptions& imu, const std::string& frame) {
  const double dt = 1.0 / imu.rate_hz;
  sensor_msgs::Imu msg;
  msg.header.stamp = io::rosTime(sample.t_ns);
  msg.header.frame_id = frame;
  msg.orientation.w = 1.0;
  msg.orientation_covariance[0] = -1.0;
  msg.angular_velocity = vectorMessage(sample.gyro_b);
  msg.linear_acceleration = vectorMessage(sample.accel_b);
  setDiagonal3(msg.angular_velocity_covariance,
               Eigen::Vector3d::Constant(imu.noise.gyroscope_noise_density / std::sqrt(dt)));
  setDiagonal3(msg.linear_acceleration_covariance,
               Eigen::Vector3d::Constant(imu.noise.accelerometer_noise_density / std::sqrt(dt)));
  return msg;
}

}  // namespace detail
}  // namespace simulation
}  // namespace obscal
