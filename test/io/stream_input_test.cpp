// The input layer's IMU loader (stream_input.h loadImuStream) on the EuRoC MH_01 IMU file recorded
// by others (E-notation stamps, 7 junk lines at the end) and on a bag written by the simulator.
#include "obscal/io/stream_input.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "obscal/core/errors.h"
#include "obscal/io/input_error.h"
#include "shared_data.h"
#include "unique_temp_path.h"
#ifdef OBSCAL_WITH_ROS
#include "obscal/simulation/bag_writer.h"
#endif

namespace obscal::io {
namespace {

const std::string kImuFile = test::sharedDataDir() + "/euroc_mh01/imu0_data.csv";

TEST(ImuStreamInputTest, EurocFileReportsTheJunkLinesByNumber) {
  OBSCAL_REQUIRE_SHARED_FILE(kImuFile);
  // Strict: the first junk line (36822, ",,,,,,") is an error naming the file and line.
  try {
    loadImuStream(imuFileRequest(kImuFile));
    FAIL() << "junk lines accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), kImuFile);
    EXPECT_EQ(e.line(), 36822u);
  }
  ImuStreamRequest request = imuFileRequest(kImuFile);
  request.read.skip_invalid_lines = true;
  const LoadedImuStream stream = loadImuStream(request);
  // 36828 lines: one header comment, 36820 readings at 200 Hz, 7 junk lines (36822-36828).
  EXPECT_EQ(stream.readings.size(), 36820u);
  const StreamSummary& s = stream.summary;
  EXPECT_EQ(s.role, "imu");
  EXPECT_EQ(s.source, kImuFile);
  EXPECT_EQ(s.report.format, "euroc-imu");
  EXPECT_EQ(s.report.data_lines, 36827u);
  EXPECT_EQ(s.report.accepted, 36820u);
  EXPECT_EQ(s.report.invalid_lines, 7u);
  EXPECT_EQ(s.report.duplicate_stamps, 0u);
  EXPECT_EQ(s.report.out_of_order, 0u);
  ASSERT_EQ(s.report.issues.size(), 7u);
  for (std::size_t k = 0; k < 7; ++k) EXPECT_EQ(s.report.issues[k].line, 36822u + k);
  // E-notation stamps converted exactly: 1.40363657975856E+018 and 1.40363676385356E+018 ns.
  EXPECT_EQ(s.first_ns, 1403636579758560000);
  EXPECT_EQ(s.last_ns, 1403636763853560000);
  EXPECT_EQ(stream.readings.back().t_ns, s.last_ns);
  EXPECT_EQ(stream.readings.front().gyro, Eigen::Vector3d(-0.0991347015, 0.1473057889, 0.0272271363));
  EXPECT_EQ(stream.readings.front().accel, Eigen::Vector3d(8.1476917083, -0.3759215833, -2.40262925));
}

TEST(ImuStreamInputTest, ARequestNamesOneSource) {
  EXPECT_THROW(loadImuStream(ImuStreamRequest{}), InvalidArgument);
  ImuStreamRequest both = imuBagTopicRequest("a.bag", "/imu");
  both.file = "imu.csv";
  EXPECT_THROW(loadImuStream(both), InvalidArgument);
}

#ifdef OBSCAL_WITH_ROS
TEST(ImuStreamInputTest, SimulatedBagGivesBackTheSimulatedSamples) {
  simulation::Scenario scenario;
  scenario.motion.duration_s = 2.0;
  scenario.seed = 3;
  scenario.imu.noise.gyroscope_noise_density = 1.7e-4;
  scenario.imu.noise.accelerometer_noise_density = 2.0e-3;
  scenario.imu.noise.gyroscope_random_walk = 1.9e-5;
  scenario.imu.noise.accelerometer_random_walk = 3.0e-3;
  scenario.imu.noise.initial_gyro_bias_b = Eigen::Vector3d(0.01, -0.02, 0.005);
  const simulation::SimulatedData data = simulation::simulate(scenario);
  const std::filesystem::path bag = test::uniqueTempPath("imu_stream_input.bag");
  simulation::writeBag(bag.string(), scenario, data);

  const LoadedImuStream stream = loadImuStream(imuBagTopicRequest(bag.string(), "/imu"));
  ASSERT_EQ(stream.readings.size(), data.imu.size());
  for (std::size_t k = 0; k < data.imu.size(); ++k) {
    EXPECT_EQ(stream.readings[k].t_ns, data.imu[k].t_ns) << k;
    EXPECT_EQ(stream.readings[k].gyro, data.imu[k].gyro_b) << k;  // doubles in the message: exact
    EXPECT_EQ(stream.readings[k].accel, data.imu[k].accel_b) << k;
  }
  EXPECT_EQ(stream.summary.source, bag.string() + " [/imu]");
  EXPECT_EQ(stream.summary.report.accepted, data.imu.size());
  EXPECT_EQ(stream.summary.first_ns, data.imu.front().t_ns);
  EXPECT_EQ(stream.summary.last_ns, data.imu.back().t_ns);
  // A topic of another type is refused naming it.
  try {
    loadImuStream(imuBagTopicRequest(bag.string(), "/odom"));
    FAIL() << "an odometry topic read as IMU";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nav_msgs/Odometry"), std::string::npos) << e.what();
  }
  std::filesystem::remove(bag);
}
#endif

}  // namespace
}  // namespace obscal::io
