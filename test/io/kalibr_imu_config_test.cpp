// The IMU noise reader on the files users have (OpenVINS' Kalibr imu chain and EuRoC's sensor.yaml
// from ../shared/data, a flat Kalibr imu.yaml) and on broken ones: each error names the file, the
// key and, where YAML gives one, the line.
#include "obscal/io/kalibr_imu_config.h"

#include <functional>

#include <gtest/gtest.h>

#include "obscal/io/input_error.h"
#include "shared_data.h"

namespace obscal::io {
namespace {

const std::string kData = test::sharedDataDir();

// The ADIS16448 of EuRoC, as both shared files give it.
void expectEurocAdis16448(const KalibrImuConfig& c) {
  EXPECT_EQ(c.gyroscope_noise_density, 1.6968e-04);
  EXPECT_EQ(c.gyroscope_random_walk, 1.9393e-05);
  EXPECT_EQ(c.accelerometer_noise_density, 2.0e-3);
  EXPECT_EQ(c.accelerometer_random_walk, 3.0e-3);
  EXPECT_EQ(c.rate_hz, 200.0);
}

std::string errorOf(const std::function<void()>& read) {
  try {
    read();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string errorOfText(const std::string& text, const std::string& entry = "") {
  return errorOf([&] { parseKalibrImuConfig(text, "imu.yaml", entry); });
}

const char* const kFlat =
    "accelerometer_noise_density: 1.86e-03\n"
    "accelerometer_random_walk: 4.33e-04\n"
    "gyroscope_noise_density: 1.87e-04\n"
    "gyroscope_random_walk: 2.66e-05\n"
    "rostopic: /imu0\n"
    "update_rate: 200.0\n";

TEST(KalibrImuConfigTest, ReadsTheKalibrImuChainOfOpenVins) {
  const std::string path = kData + "/kalibr_configs/euroc_kalibr_imu_chain.yaml";
  OBSCAL_REQUIRE_SHARED_FILE(path);
  const KalibrImuConfig c = readKalibrImuConfig(path);
  expectEurocAdis16448(c);
  ASSERT_TRUE(c.rostopic.has_value());
  EXPECT_EQ(*c.rostopic, "/imu0");
  EXPECT_EQ(c.source, path + ":imu0");
}

TEST(KalibrImuConfigTest, ReadsTheEurocSensorYaml) {
  const std::string path = kData + "/euroc_mh01/imu0_sensor.yaml";
  OBSCAL_REQUIRE_SHARED_FILE(path);
  const KalibrImuConfig c = readKalibrImuConfig(path);
  expectEurocAdis16448(c);
  EXPECT_FALSE(c.rostopic.has_value());
  EXPECT_EQ(c.source, path);
}

TEST(KalibrImuConfigTest, ReadsAFlatKalibrImuYaml) {
  const KalibrImuConfig c = parseKalibrImuConfig(kFlat, "imu.yaml");
  EXPECT_EQ(c.accelerometer_noise_density, 1.86e-03);
  EXPECT_EQ(c.accelerometer_random_walk, 4.33e-04);
  EXPECT_EQ(c.gyroscope_noise_density, 1.87e-04);
  EXPECT_EQ(c.gyroscope_random_walk, 2.66e-05);
  EXPECT_EQ(c.rate_hz, 200.0);
  EXPECT_EQ(c.rostopic.value_or(""), "/imu0");
}

TEST(KalibrImuConfigTest, ACameraChainHasNoImuNoise) {
  const std::string path = kData + "/kalibr_configs/euroc_kalibr_imucam_chain.yaml";
  OBSCAL_REQUIRE_SHARED_FILE(path);
  const std::string e = errorOf([&] { readKalibrImuConfig(path); });
  EXPECT_NE(e.find(path + ": no IMU noise"), std::string::npos) << e;
}

TEST(KalibrImuConfigTest, SeveralImusNeedTheEntryNamed) {
  const std::string text =
      "imu0:\n  gyroscope_noise_density: 1.0e-4\n  gyroscope_random_walk: 1.0e-5\n"
      "  accelerometer_noise_density: 1.0e-3\n  accelerometer_random_walk: 1.0e-4\n  update_rate: 200.0\n"
      "imu1:\n  gyroscope_noise_density: 2.0e-4\n  gyroscope_random_walk: 2.0e-5\n"
      "  accelerometer_noise_density: 2.0e-3\n  accelerometer_random_walk: 2.0e-4\n  update_rate: 400.0\n";
  const std::string e = errorOfText(text);
  EXPECT_NE(e.find("imu.yaml: holds several IMUs (imu0, imu1)"), std::string::npos) << e;
  const KalibrImuConfig second = parseKalibrImuConfig(text, "imu.yaml", "imu1");
  EXPECT_EQ(second.rate_hz, 400.0);
  EXPECT_EQ(second.gyroscope_noise_density, 2.0e-4);
  EXPECT_EQ(second.source, "imu.yaml:imu1");
  EXPECT_EQ(parseKalibrImuConfig(text, "imu.yaml", "imu0").rate_hz, 200.0);
  EXPECT_NE(errorOfText(text, "imu2").find("imu.yaml: no entry 'imu2'"), std::string::npos);
  // An error inside an entry names the entry.
  const std::string negative = "imu0:\n  gyroscope_noise_density: -1\n";
  EXPECT_NE(errorOfText(negative).find("imu.yaml:imu0:2: 'gyroscope_noise_density' must be > 0"), std::string::npos)
      << errorOfText(negative);
}

TEST(KalibrImuConfigTest, ErrorsNameTheFileTheLineAndTheKey) {
  struct Case {
    std::string text;
    std::string expected;
  };
  const std::string flat = kFlat;
  const auto with = [&](const std::string& key_line, const std::string& replacement) {
    std::string t = flat;
    const std::size_t at = t.find(key_line);
    return t.replace(at, t.find('\n', at) - at, replacement);
  };
  for (const Case& c : {
           Case{with("gyroscope_random_walk", ""), "imu.yaml: missing key 'gyroscope_random_walk'"},
           Case{with("gyroscope_noise_density", "gyroscope_noise_density: -1.87e-04"),
                "imu.yaml:3: 'gyroscope_noise_density' must be > 0, is -1.87e-04"},
           Case{with("accelerometer_random_walk", "accelerometer_random_walk: 0"),
                "imu.yaml:2: 'accelerometer_random_walk' must be > 0"},
           Case{with("accelerometer_noise_density", "accelerometer_noise_density: .nan"),
                "imu.yaml:1: 'accelerometer_noise_density' is '.nan', not a finite number"},
           Case{with("update_rate", "update_rate: .inf"), "imu.yaml:6: 'update_rate' is '.inf', not a finite number"},
           Case{with("update_rate", "update_rate: fast"), "imu.yaml:6: 'update_rate' is 'fast'"},
           Case{with("update_rate", "update_rate: [200]"), "imu.yaml:6: 'update_rate' must be a number"},
           Case{with("update_rate", ""), "imu.yaml: missing key 'update_rate' (Kalibr) or 'rate_hz' (EuRoC)"},
           Case{flat + "rate_hz: 100\n", "imu.yaml:7: 'update_rate' and 'rate_hz' disagree"},
           Case{with("rostopic", "rostopic: [a, b]"), "imu.yaml:5: 'rostopic' must be a topic name"},
           Case{flat + "sensor_type: camera\n", "imu.yaml:7: 'sensor_type' is 'camera', not 'imu'"},
           Case{"gyroscope_noise_density: [1, 2\n", "imu.yaml:2: not valid YAML"},
           Case{"- 1\n- 2\n", "imu.yaml: expected a YAML map of IMU parameters"},
           Case{"", "imu.yaml: expected a YAML map"},
       }) {
    const std::string e = errorOfText(c.text);
    EXPECT_NE(e.find(c.expected), std::string::npos) << "expected '" << c.expected << "' in: " << e;
  }
}

TEST(KalibrImuConfigTest, MissingFileAndDirectoryAreNamed) {
  EXPECT_NE(errorOf([] { readKalibrImuConfig("/nonexistent/imu.yaml"); }).find("/nonexistent/imu.yaml: cannot open"),
            std::string::npos);
  const std::string dir = ::testing::TempDir();
  EXPECT_NE(errorOf([&] { readKalibrImuConfig(dir); }).find("is a directory"), std::string::npos);
}

}  // namespace
}  // namespace obscal::io
