// A ROS 1 bag of IMU configuration F with a known truth, for the node tests: test/support's case of an
// IMU against a drifting odometry (calibration_data.h, sensor_odometry), written as the topics a robot
// has. imu_topic: sensor_msgs/Imu at 200 Hz (the body b, body time); odometry_topic: nav_msgs/Odometry
// at 20 Hz, the sensor c's pose T_oc = T_oa T_ab T_bc in an odometry world o tilted against gravity,
// drifting as a random walk, stamped in the sensor's clock t_c = t_b - tau_bc, with c's true twist and
// an all-zero pose covariance (none known: the configured noise is used).
#pragma once

#include <string>

#include "calibration_data.h"

namespace obscal::test {

struct ImuOdometryBag {
  CalibrationCase truth;  // T_bc, tau_bc_s, the drift levels and the IMU's densities
  std::string imu_topic = "/imu/data";
  std::string odometry_topic = "/wheel/odom";
};

// The case the bag holds: 40 s of general motion (test/calib/imu_calibrator_test.cpp's F case).
ImuOdometryBag imuOdometryBagCase();
// Writes the bag; throws obscal::Error when it cannot.
void writeImuOdometryBag(const std::string& path, const ImuOdometryBag& bag);
// The IMU's densities as a Kalibr imu.yaml (~imu_config, --imu-config).
std::string kalibrImuYaml(const CalibrationCase& c);

}  // namespace obscal::test
