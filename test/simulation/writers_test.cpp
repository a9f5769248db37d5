// The TUM, EuRoC IMU CSV and ground-truth YAML writers round trip, and writes are atomic.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "obscal/core/errors.h"
#include "obscal/io/atomic_file.h"
#include "obscal/io/imu_files.h"
#include "obscal/simulation/imu_csv_writer.h"
#include "obscal/simulation/truth_yaml_writer.h"
#include "obscal/simulation/tum_writer.h"
#include "test_directory.h"

namespace obscal {
namespace simulation {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Parses "sec.nanosec" into integer nanoseconds, as a TUM reader must to keep stamps exact.
Timestamp parseStamp(const std::string& text) {
  const std::size_t dot = text.find('.');
  return std::stoll(text.substr(0, dot)) * kNanosecondsPerSecond + std::stoll(text.substr(dot + 1));
}

Scenario testScenario() {
  Scenario scenario;
  scenario.motion_type = MotionType::kOneAxisRotation;
  scenario.motion.duration_s = 2.0;
  scenario.extrinsic = {SE3(SO3::Exp(Eigen::Vector3d(0.1, 0.2, -0.3)), Eigen::Vector3d(0.5, -0.25, 0.125)), 0.015};
  scenario.local_pose.noise.rotation_rad = Eigen::Vector3d(0.001, 0.002, 0.003);
  scenario.seed = 42;
  return scenario;
}

TEST(TumWriterTest, RoundTripsStampsPosesAndQuaternionOrder) {
  const TestDirectory directory;
  const SimulatedData data = simulate(testScenario());
  writeTum(directory.file("local.tum"), data.local_poses);
  std::ifstream in(directory.file("local.tum"));
  std::string line;
  std::size_t count = 0;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string stamp;
    double x, y, z, qx, qy, qz, qw;
    ASSERT_TRUE(fields >> stamp >> x >> y >> z >> qx >> qy >> qz >> qw) << line;
    ASSERT_EQ(stamp.size() - stamp.find('.'), 10U) << "9 decimals: " << stamp;
    const StampedPose& expected = data.local_poses.at(count);
    EXPECT_EQ(parseStamp(stamp), expected.t_ns);
    EXPECT_EQ(Eigen::Vector3d(x, y, z), expected.T_ab.translation());
    const SO3 C = SO3::fromQuaternion(Eigen::Quaterniond(qw, qx, qy, qz));
    EXPECT_TRUE(C.isApprox(expected.T_ab.rotation(), 1e-15));
    ++count;
  }
  EXPECT_EQ(count, data.local_poses.size());
}

TEST(TumWriterTest, FormatsNegativeAndSubSecondStamps) {
  EXPECT_EQ(formatTumLine(-1'500'000'001, SE3()).substr(0, 13), "-1.500000001 ");
  EXPECT_EQ(formatTumLine(7, SE3()), "0.000000007 0 0 0 0 0 0 1");
}

TEST(TruthYamlWriterTest, RecordsExtrinsicTimeOffsetAndSetup) {
  const TestDirectory directory;
  const Scenario scenario = testScenario();
  const SimulatedData data = simulate(scenario);
  writeTruthYaml(directory.file("truth.yaml"), scenario, data.motion);
  const YAML::Node truth = YAML::LoadFile(directory.file("truth.yaml"));

  EXPECT_EQ(truth["motion_type"].as<std::string>(), "one-axis-rotation");
  EXPECT_EQ(truth["constraints"][0].as<std::string>(), "fixed-rotation-axis");
  EXPECT_EQ(truth["timeshift_sensor_body"].as<double>(), 0.015);
  EXPECT_EQ(truth["seed"].as<int>(), 42);
  EXPECT_EQ(truth["duration_s"].as<double>(), 2.0);
  const Eigen::Matrix4d T_bc = scenario.extrinsic.T_bc.matrix();
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) EXPECT_EQ(truth["T_body_sensor"][i][j].as<double>(), T_bc(i, j));
  }
  const YAML::Node q = truth["extrinsic"]["q_body_sensor_xyzw"];
  const Eigen::Quaterniond q_bc(q[3].as<double>(), q[0].as<double>(), q[1].as<double>(), q[2].as<double>());
  EXPECT_TRUE(SO3::fromQuaternion(q_bc).isApprox(scenario.extrinsic.T_bc.rotation(), 1e-15));
  EXPECT_EQ(truth["extrinsic"]["r_body_sensor"][2].as<double>(), 0.125);
  EXPECT_EQ(truth["rates_hz"]["imu"].as<double>(), 200.0);
  EXPECT_EQ(truth["noise"]["local_pose"]["rotation_rad"][1].as<double>(), 0.002);
  EXPECT_EQ(truth["noise"]["imu"]["gyroscope_noise_density"].as<double>(), 0.0);
}

// EuRoC's ADIS16448 densities and non-zero initial biases, so that noise and bias are in the samples.
Scenario noisyImuScenario() {
  Scenario scenario = testScenario();
  ImuNoise& imu = scenario.imu.noise;
  imu.gyroscope_noise_density = 1.6968e-04;
  imu.gyroscope_random_walk = 1.9393e-05;
  imu.accelerometer_noise_density = 2.0e-3;
  imu.accelerometer_random_walk = 3.0e-3;
  imu.initial_gyro_bias_b = Eigen::Vector3d(0.002, -0.001, 0.0005);
  imu.initial_accel_bias_b = Eigen::Vector3d(0.05, 0.02, -0.03);
  scenario.imu.rate_hz = 250.0;
  return scenario;
}

TEST(ImuCsvWriterTest, TheImuReaderGetsEverySampleBackExactly) {
  const TestDirectory directory;
  const SimulatedData data = simulate(noisyImuScenario());
  ASSERT_GT(data.imu.size(), 400U);
  writeEurocImu(directory.file("imu0.csv"), data.imu);
  io::ReadReport report;
  const std::vector<io::ImuReading> read = io::readImuFile(directory.file("imu0.csv"), {}, &report);
  EXPECT_EQ(report.format, "euroc-imu");
  EXPECT_EQ(report.invalid_lines, 0U);
  ASSERT_EQ(read.size(), data.imu.size());
  for (std::size_t k = 0; k < read.size(); ++k) {
    EXPECT_EQ(read[k].t_ns, data.imu[k].t_ns) << k;
    EXPECT_EQ(read[k].gyro, data.imu[k].gyro_b) << k;
    EXPECT_EQ(read[k].accel, data.imu[k].accel_b) << k;
  }
  EXPECT_EQ(formatEurocImuLine(ImuSample{1700000000000000001, Eigen::Vector3d(0.5, -1e-05, 0), Eigen::Vector3d(0, 0, 9.80665),
                                         Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}),
            "1700000000000000001,0.5,-1e-05,0,0,0,9.80665");
}

TEST(TruthYamlWriterTest, RecordsTheImuNoiseAndRate) {
  const TestDirectory directory;
  const Scenario scenario = noisyImuScenario();
  writeTruthYaml(directory.file("truth.yaml"), scenario, simulate(scenario).motion);
  const YAML::Node truth = YAML::LoadFile(directory.file("truth.yaml"));
  const YAML::Node imu = truth["noise"]["imu"];
  const ImuNoise& noise = scenario.imu.noise;
  EXPECT_EQ(truth["rates_hz"]["imu"].as<double>(), 250.0);
  EXPECT_EQ(imu["gyroscope_noise_density"].as<double>(), noise.gyroscope_noise_density);
  EXPECT_EQ(imu["gyroscope_random_walk"].as<double>(), noise.gyroscope_random_walk);
  EXPECT_EQ(imu["accelerometer_noise_density"].as<double>(), noise.accelerometer_noise_density);
  EXPECT_EQ(imu["accelerometer_random_walk"].as<double>(), noise.accelerometer_random_walk);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(imu["initial_gyro_bias"][i].as<double>(), noise.initial_gyro_bias_b(i));
    EXPECT_EQ(imu["initial_accel_bias"][i].as<double>(), noise.initial_accel_bias_b(i));
  }
}

TEST(AtomicFileTest, FailedWriteLeavesTheOldFileAndNoTemporary) {
  const TestDirectory directory;
  const std::string path = directory.file("out.txt");
  io::writeTextFileAtomically(path, "old\n");
  EXPECT_THROW(io::writeFileAtomically(path,
                                   [](const std::string& temporary) {
                                     std::ofstream(temporary) << "half";
                                     throw std::runtime_error("simulated failure mid-write");
                                   }),
               std::runtime_error);
  EXPECT_EQ(readFile(path), "old\n");
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(directory.path())) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 1U);
}

TEST(AtomicFileTest, UnwritableDirectoryThrowsObscalError) {
  const TestDirectory directory;
  EXPECT_THROW(io::writeTextFileAtomically(directory.file("missing/out.txt"), "x"), Error);
}

}  // namespace
}  // namespace simulation
}  // namespace obscal
