// Reader for IMU noise files: Kalibr's imu.yaml and EuRoC's sensor.yaml.
//
// Accepted layouts (YAML; an OpenCV-style "%YAML:1.0" first line is accepted):
//   flat        the keys at the top level: Kalibr's imu.yaml (`update_rate`, `rostopic`) and EuRoC's
//               imu0/sensor.yaml (`rate_hz`; with `sensor_type: imu`, any other sensor_type is refused)
//   chain       the keys under an `imuN:` map (Kalibr's imu chain, as OpenVINS ships it:
//               `imu0: {accelerometer_noise_density: ..., update_rate: ..., rostopic: ...}`).
//               With several imuN entries, `chain_entry` names the one to read; without it the
//               file is refused, naming the entries.
// Keys read (continuous-time densities, Kalibr's definitions; further keys are ignored):
//   gyroscope_noise_density      rad / s / sqrt(Hz)     (gyro white noise)
//   gyroscope_random_walk        rad / s^2 / sqrt(Hz)   (gyro bias diffusion)
//   accelerometer_noise_density  m / s^2 / sqrt(Hz)     (accelerometer white noise)
//   accelerometer_random_walk    m / s^3 / sqrt(Hz)     (accelerometer bias diffusion)
//   update_rate or rate_hz       Hz (both given: they must agree)
//   rostopic                     optional, a string
//
// Contract: every number is a plain decimal scalar, finite and > 0; each of the five is required.
// Any violation, a file that is missing, unreadable, a directory, not YAML or not a map throws
// InputError naming the file, the line (from 1, where YAML gives one) and the key at fault. Never
// any other exception.
#pragma once

#include <optional>
#include <string>

namespace obscal::io {

struct KalibrImuConfig {
  std::string source;  // the file, and ":imuN" for a chain entry
  double gyroscope_noise_density = 0.0;      // rad / s / sqrt(Hz)
  double gyroscope_random_walk = 0.0;        // rad / s^2 / sqrt(Hz)
  double accelerometer_noise_density = 0.0;  // m / s^2 / sqrt(Hz)
  double accelerometer_random_walk = 0.0;    // m / s^3 / sqrt(Hz)
  double rate_hz = 0.0;
  std::optional<std::string> rostopic;
};

KalibrImuConfig readKalibrImuConfig(const std::string& path, const std::string& chain_entry = "");
// The same from text already read; `source` names it in errors.
KalibrImuConfig parseKalibrImuConfig(const std::string& text, const std::string& source,
                                     const std::string& chain_entry = "");

}  // namespace obscal::io
