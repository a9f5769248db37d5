#include "imu_odometry_bag.h"

#include <sstream>

#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <sensor_msgs/Imu.h>

#include "obscal/io/ros_message_conversion.h"

namespace obscal::test {
namespace {

geometry_msgs::Vector3 vectorMessage(const Eigen::Vector3d& v) {
  geometry_msgs::Vector3 m;
  m.x = v.x();
  m.y = v.y();
  m.z = v.z();
  return m;
}

}  // namespace

ImuOdometryBag imuOdometryBagCase() {
  ImuOdometryBag b;
  b.truth.imu_body = true;
  b.truth.sensor_odometry = true;
  b.truth.odometry_drifts = true;
  b.truth.local_rate_hz = 20.0;
  b.truth.T_oa = SE3(SO3::Exp(Eigen::Vector3d(0.06, -0.04, 1.1)), Eigen::Vector3d(3.0, -2.0, 0.5));
  return b;
}

void writeImuOdometryBag(const std::string& path, const ImuOdometryBag& b) {
  const CalibrationCase& c = b.truth;
  const simulation::SimulatedData data = simulateCase(c);
  const MeasurementLog log = measurementLog(c, data);  // the IMU readings and T_oc in c's clock
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  for (const StampedImuSample& u : log.imu) {
    sensor_msgs::Imu m;
    m.header.stamp = io::rosTime(u.t_ns);
    m.header.frame_id = "imu";
    m.orientation_covariance[0] = -1.0;  // no orientation
    m.angular_velocity = vectorMessage(u.sample.gyro);
    m.linear_acceleration = vectorMessage(u.sample.accel);
    bag.write(b.imu_topic, m.header.stamp, m);
  }
  const Eigen::Matrix3d C_cb = c.T_bc.rotation().inverse().matrix();
  for (const GlobalMeasurement& g : log.global) {
    const simulation::KinematicState s = data.motion.stateAt(g.t_c_ns + fromSeconds(c.tau_bc_s));
    nav_msgs::Odometry m;
    m.header.stamp = io::rosTime(g.t_c_ns);
    m.header.frame_id = "odom";
    m.child_frame_id = "wheels";
    m.pose.pose = io::poseToRos(g.T_ac);
    // The sensor's twist in its own frame: omega_c = C_cb omega_b, v_c = C_cb (v_b + omega_b x r_cb_b).
    m.twist.twist.angular = vectorMessage(C_cb * s.omega_ba_b);
    m.twist.twist.linear = vectorMessage(C_cb * (s.v_ba_b() + s.omega_ba_b.cross(c.T_bc.translation())));
    bag.write(b.odometry_topic, m.header.stamp, m);
  }
  bag.close();
}

std::string kalibrImuYaml(const CalibrationCase& c) {
  std::ostringstream out;
  out.precision(10);
  out << "gyroscope_noise_density: " << c.imu_noise.gyroscope_noise_density << "\n"
      << "gyroscope_random_walk: " << c.imu_noise.gyroscope_random_walk << "\n"
      << "accelerometer_noise_density: " << c.imu_noise.accelerometer_noise_density << "\n"
      << "accelerometer_random_walk: " << c.imu_noise.accelerometer_random_walk << "\n"
      << "update_rate: " << c.imu_rate_hz << "\n";
  return out.str();
}

}  // namespace obscal::test
