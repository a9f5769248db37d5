// EuRoC IMU CSV files of a simulated IMU stream, the format obscal's IMU reader takes
// (obscal/io/imu_files.h) and EuRoC's mav0/imu0/data.csv has.
//
// Format: EuRoC's header line
//   #timestamp [ns],w_RS_S_x [rad s^-1],w_RS_S_y [rad s^-1],w_RS_S_z [rad s^-1],a_RS_S_x [m s^-2],a_RS_S_y [m s^-2],a_RS_S_z [m s^-2]
// then one reading per line: the body-time stamp in integer nanoseconds, the measured angular rate
// (gyro_b) and the specific force (accel_b), each as the shortest text that reads back as the same
// double, so a reader gets every sample back exactly. The true biases are not written (they are
// truth, not measurements). Written atomically (atomic_file.h); throws obscal::Error if the file
// cannot be written.
#pragma once

#include <string>
#include <vector>

#include "obscal/simulation/sensor_streams.h"

namespace obscal {
namespace simulation {

// One data line (without newline).
std::string formatEurocImuLine(const ImuSample& sample);

void writeEurocImu(const std::string& path, const std::vector<ImuSample>& samples);

}  // namespace simulation
}  // namespace obscal
