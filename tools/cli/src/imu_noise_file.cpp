#include "obscal/cli/imu_noise_file.h"

#include "obscal/io/kalibr_imu_config.h"

namespace obscal::cli {

ImuNoiseDensities readImuNoise(const std::string& path) {
  const io::KalibrImuConfig c = io::readKalibrImuConfig(path);
  return {c.gyroscope_noise_density, c.gyroscope_random_walk, c.accelerometer_noise_density,
          c.accelerometer_random_walk};
}

}  // namespace obscal::cli
