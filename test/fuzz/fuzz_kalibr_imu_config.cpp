// libFuzzer target: the IMU noise file reader (obscal/io/kalibr_imu_config.h: Kalibr imu.yaml, a
// Kalibr imu chain, EuRoC sensor.yaml). The property: every input is either read, with every
// density and the rate finite and > 0, or refused with obscal::io::InputError; any other exception
// (a yaml-cpp exception escaping, say), a crash or a sanitizer finding is a bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "fuzz_input_file.h"
#include "obscal/io/input_error.h"
#include "obscal/io/kalibr_imu_config.h"

namespace {

bool positiveFinite(double value) { return std::isfinite(value) && value > 0.0; }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace obscal::io;
  const std::string path = obscal::fuzz::writeInputFile(data, size, ".yaml");
  // Without an entry (flat or the only imuN), and naming imu1 as a multi-IMU chain would.
  for (const char* entry : {"", "imu1"}) {
    try {
      const KalibrImuConfig c = readKalibrImuConfig(path, entry);
      if (!positiveFinite(c.gyroscope_noise_density) || !positiveFinite(c.gyroscope_random_walk) ||
          !positiveFinite(c.accelerometer_noise_density) || !positiveFinite(c.accelerometer_random_walk) ||
          !positiveFinite(c.rate_hz) || (c.rostopic && c.rostopic->empty())) {
        std::abort();
      }
    } catch (const InputError&) {
      // refused with a message naming the file: the expected outcome for bad input
    }
  }
  return 0;
}
