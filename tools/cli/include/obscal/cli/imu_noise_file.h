// The IMU noise of the calibrating tools' --imu-config FILE (the ROS node's ~imu_config): a Kalibr
// imu.yaml, a Kalibr imu chain or a EuRoC sensor.yaml, read by io::readKalibrImuConfig, as the
// calibrator's ImuNoiseDensities. Throws io::InputError (an InvalidArgument) naming the file, line
// and key, as that reader says.
#pragma once

#include <string>

#include "obscal/calib/calibrator_options.h"

namespace obscal::cli {

ImuNoiseDensities readImuNoise(const std::string& path);

}  // namespace obscal::cli
