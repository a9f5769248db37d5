// Reader for EuRoC IMU CSV files: `t[ns], w_x, w_y, w_z, a_x, a_y, a_z` (rad/s, m/s^2).
//
// Same contract as pose_files.h (exact nanosecond stamps, E-notation accepted, invalid lines
// thrown or, with ReadOptions::skip_invalid_lines, counted and reported with their line numbers,
// sorting and de-duplication with counts).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "obscal/core/time.h"
#include "obscal/io/pose_files.h"

namespace obscal::io {

struct ImuReading {
  Timestamp t_ns = 0;
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();   // omega measured, rad/s
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();  // specific force, m/s^2
};

std::vector<ImuReading> readImuFile(const std::string& path, const ReadOptions& options = {},
                                    ReadReport* report = nullptr);

}  // namespace obscal::io
