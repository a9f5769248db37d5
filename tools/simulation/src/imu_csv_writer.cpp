#include "obscal/simulation/imu_csv_writer.h"

#include "number_format.h"
#include "obscal/io/atomic_file.h"

namespace obscal {
namespace simulation {

std::string formatEurocImuLine(const ImuSample& sample) {
  std::string line = std::to_string(sample.t_ns);
  for (const Eigen::Vector3d* v : {&sample.gyro_b, &sample.accel_b}) {
    for (int i = 0; i < 3; ++i) line += "," + detail::formatDouble((*v)(i));
  }
  return line;
}

void writeEurocImu(const std::string& path, const std::vector<ImuSample>& samples) {
  std::string text =
      "#timestamp [ns],w_RS_S_x [rad s^-1],w_RS_S_y [rad s^-1],w_RS_S_z [rad s^-1],"
      "a_RS_S_x [m s^-2],a_RS_S_y [m s^-2],a_RS_S_z [m s^-2]\n";
  for (const ImuSample& sample : samples) text += formatEurocImuLine(sample) + "\n";
  io::writeTextFileAtomically(path, text);
}

}  // namespace simulation
}  // namespace obscal
