// obscal_calibrate with an IMU as the body stream (--imu FILE, --imu-topic TOPIC, --imu-config FILE)
// on simulated general motion with a known truth: the simulator's IMU (EuRoC's ADIS16448 densities,
// small biases) against the global pose sensor, from a EuRoC IMU CSV and from a bag.
//
// Tolerance as in simulated_inputs_test.cpp: |estimate - truth| <= min(4 sigma, tolerance) per axis.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "obscal/io/atomic_file.h"
#include "obscal/simulation/bag_writer.h"
#include "obscal/simulation/imu_csv_writer.h"
#include "obscal/simulation/tum_writer.h"
#include "process_directory.h"
#include "result_file.h"
#include "tool_run.h"

namespace obscal::test {
namespace {

struct ImuDataSet {
  simulation::Scenario scenario;
  simulation::SimulatedData data;
  std::string imu_csv, global_tum, bag, imu_yaml;
};

simulation::Scenario imuScenario() {
  simulation::Scenario s;
  s.motion_type = simulation::MotionType::kGeneral;
  s.motion.duration_s = 30.0;
  s.seed = 11;
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  s.extrinsic.T_bc = SE3(SO3::Exp(40.0 * M_PI / 180.0 * axis), Eigen::Vector3d(0.2, -0.1, 0.3));
  s.extrinsic.tau_bc_s = 0.015;
  s.global_pose.rate_hz = 20.0;
  s.global_pose.noise = {Eigen::Vector3d::Constant(2e-3), Eigen::Vector3d::Constant(5e-3)};
  s.imu.noise = {1.6968e-04, 1.9393e-05, 2.0e-3, 3.0e-3, Eigen::Vector3d(0.003, -0.002, 0.001),
                 Eigen::Vector3d(0.03, -0.02, 0.04)};
  return s;
}

const ImuDataSet& imuDataSet() {
  static const ImuDataSet set = [] {
    ImuDataSet d{imuScenario(), simulation::simulate(imuScenario()), {}, {}, {}, {}};
    const simulation::Scenario& s = d.scenario;
    const std::string dir = processDirectory() + "imu_body_";
    d.imu_csv = dir + "imu0.csv";
    d.global_tum = dir + "global.tum";
    d.bag = dir + "simulation.bag";
    d.imu_yaml = dir + "imu.yaml";
    simulation::writeEurocImu(d.imu_csv, d.data.imu);
    simulation::writeTum(d.global_tum, d.data.global_poses);
    simulation::writeBag(d.bag, s, d.data);
    // The densities the data were simulated with, as a Kalibr imu.yaml.
    io::writeTextFileAtomically(d.imu_yaml,
                                "accelerometer_noise_density: 2.0e-3\naccelerometer_random_walk: 3.0e-3\n"
                                "gyroscope_noise_density: 1.6968e-04\ngyroscope_random_walk: 1.9393e-05\n"
                                "rostopic: /imu\nupdate_rate: 200.0\n");
    return d;
  }();
  return set;
}

void expectRecovered(const nlohmann::json& parameter, int axis, double error, const std::string& what) {
  const double sigma = parameter.at("stddev")[axis].get<double>();
  const double tolerance = parameter.at("tolerance").get<double>();
  EXPECT_TRUE(parameter.at("trusted").get<bool>()) << what;
  EXPECT_LE(std::abs(error), std::min(4.0 * sigma, tolerance)) << what << " axis " << axis << ": sigma " << sigma;
}

void expectTruthRecovered(const std::string& arguments, const std::string& name) {
  const ImuDataSet& d = imuDataSet();
  const std::string output = processDirectory() + name + ".json";
  const ToolRun run = runCalibrate(arguments + " --json -q -o " + output);
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const nlohmann::json result = readJson(output);
  EXPECT_TRUE(result.at("all_trusted").get<bool>());
  const nlohmann::json& parameters = result.at("parameters");
  const SE3 estimate = extrinsicOf(result);
  const SE3& truth = d.scenario.extrinsic.T_bc;
  const Eigen::Vector3d dphi = rotationError(estimate, truth);
  const Eigen::Vector3d dr = estimate.translation() - truth.translation();
  for (int axis = 0; axis < 3; ++axis) {
    expectRecovered(parameters.at("extrinsic_rotation"), axis, dphi(axis), "rotation");
    expectRecovered(parameters.at("extrinsic_translation"), axis, dr(axis), "translation");
  }
  const double dtau = result.at("timeshift_sensor_body").get<double>() - d.scenario.extrinsic.tau_bc_s;
  expectRecovered(parameters.at("time_offset"), 0, dtau, "time offset");
  // Every IMU reading was read, and the input section names the IMU stream.
  EXPECT_EQ(result.at("input").at("imu").at("used").get<std::size_t>(), d.data.imu.size());
  EXPECT_FALSE(result.at("input").contains("local"));
}

TEST(ImuBodyCliTest, RecoversTheTruthFromAnImuCsvFile) {
  const ImuDataSet& d = imuDataSet();
  expectTruthRecovered("--imu " + d.imu_csv + " --imu-config " + d.imu_yaml + " --global " + d.global_tum, "imu_csv");
}

TEST(ImuBodyCliTest, RecoversTheTruthFromAnImuTopic) {
  const ImuDataSet& d = imuDataSet();
  expectTruthRecovered("--bag " + d.bag + " --imu-topic /imu --global-topic /global/pose --imu-config " + d.imu_yaml,
                       "imu_topic");
}

TEST(ImuBodyCliTest, BadUsageExitsTwoNamingTheOptions) {
  const ImuDataSet& d = imuDataSet();
  struct Case {
    std::string arguments;
    std::string message;
  };
  const std::string bad_yaml = processDirectory() + "bad_imu.yaml";
  io::writeTextFileAtomically(bad_yaml, "gyroscope_noise_density: -1\n");
  for (const Case& c : {
           Case{"--imu " + d.imu_csv + " --local " + d.global_tum + " --global " + d.global_tum,
                "--imu with --local calibrates the IMU against the odometry"},
           Case{"--imu-topic /imu --global " + d.global_tum + " --imu " + d.imu_csv, "--imu-topic needs --bag"},
           Case{"--bag " + d.bag + " --local-topic /odom --imu-topic /imu --global-topic /global/pose",
                "--imu-topic with --local-topic calibrates the IMU against the odometry"},
           Case{"--local " + d.global_tum + " --global " + d.global_tum + " --imu-config " + d.imu_yaml,
                "--imu-config needs an IMU body stream"},
           Case{"--imu " + d.imu_csv + " --global " + d.global_tum + " --report r.html", "--report"},
           Case{"--imu " + d.imu_csv + " --global " + d.global_tum + " --imu-config " + bad_yaml,
                "bad_imu.yaml:1: 'gyroscope_noise_density' must be > 0"},
           Case{"--bag " + d.bag + " --imu-topic /odom --global-topic /global/pose", "nav_msgs/Odometry"},
       }) {
    const ToolRun run = runCalibrate(c.arguments + " -q -o " + processDirectory() + "unused.yaml");
    EXPECT_EQ(run.exit_code, 2) << c.arguments << "\n" << run.out;
    EXPECT_NE(run.out.find(c.message), std::string::npos) << c.arguments << "\n" << run.out;
  }
}

}  // namespace
}  // namespace obscal::test
