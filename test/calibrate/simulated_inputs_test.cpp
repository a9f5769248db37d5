// obscal_calibrate recovers a known truth from simulated general motion through every input it
// reads: each supported bag message type for the local and the global stream, and each file format.
//
// Tolerance, per parameter and axis: |estimate - truth| <= min(4 sigma, tolerance), where sigma is
// the tool's own reported standard deviation and tolerance its trust tolerance (0.5 deg, 2 cm, 2 ms).
// 4 sigma: a correct, consistent estimator fails it with probability < 1e-4 per axis. The trust
// tolerance: "trusted" promises the parameter is within it, so a trusted value outside it is a bug
// even when the tool also reports a large sigma. Exit code 0: general motion determines everything.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "extra_topics_bag.h"
#include "process_directory.h"
#include "result_file.h"
#include "simulated_data_set.h"
#include "tool_run.h"

namespace obscal::test {
namespace {

struct InputCase {
  std::string name;
  std::function<std::string(const SimulatedDataSet&)> arguments;
  bool position_sensor = false;
};

std::string bagArguments(const SimulatedDataSet& d, const std::string& local, const std::string& global) {
  return "--bag " + d.bag + " --local-topic " + local + " --global-topic " + global;
}

const ExtraTopics kTopics;

std::vector<InputCase> inputCases() {
  return {
      {"OdometryAndPoseStamped", [](const SimulatedDataSet& d) { return bagArguments(d, "/odom", "/global/pose"); }},
      {"PoseStampedAndPoseStamped",
       [](const SimulatedDataSet& d) { return bagArguments(d, kTopics.pose_stamped, "/global/pose"); }},
      {"PoseWithCovarianceStampedAndPoseStamped",
       [](const SimulatedDataSet& d) { return bagArguments(d, kTopics.pose_with_covariance, "/global/pose"); }},
      {"TransformStampedAndPoseStamped",
       [](const SimulatedDataSet& d) { return bagArguments(d, kTopics.transform_stamped, "/global/pose"); }},
      {"TfMessageAndPoseStamped",
       [](const SimulatedDataSet& d) {
         return bagArguments(d, kTopics.tf, "/global/pose") + " --local-parent-frame " + kTopics.tf_parent +
                " --local-child-frame " + kTopics.tf_child;
       }},
      {"OdometryAndNavSatFix", [](const SimulatedDataSet& d) { return bagArguments(d, "/odom", "/gps/fix"); }, true},
      // PointStamped and position files carry no covariance: the user states the GPS noise (2 cm), as
      // any level given fixes all four (the default 5 mm would understate it; understated levels are
      // what SplitHalfCheckTest.FlagsAnUnderstatedNoise checks).
      {"OdometryAndPointStamped",
       [](const SimulatedDataSet& d) {
         return bagArguments(d, "/odom", kTopics.point_stamped) + " --global-translation-noise 0.02";
       },
       true},
      {"TumFiles", [](const SimulatedDataSet& d) { return "--local " + d.local_tum + " --global " + d.global_tum; }},
      {"EurocFiles",
       [](const SimulatedDataSet& d) { return "--local " + d.local_euroc + " --global " + d.global_euroc; }},
      {"HandEyeFiles",
       [](const SimulatedDataSet& d) { return "--local " + d.local_hand_eye + " --global " + d.global_hand_eye; }},
      {"TumAndPositionFile",
       [](const SimulatedDataSet& d) {
         return "--local " + d.local_tum + " --global-position " + d.positions + " --global-translation-noise 0.02";
       },
       true},
  };
}

// One axis of one parameter: within min(4 sigma, tolerance) of the truth.
void expectRecovered(const nlohmann::json& parameter, int axis, double error, const std::string& what) {
  const double sigma = parameter.at("stddev")[axis].get<double>();
  const double tolerance = parameter.at("tolerance").get<double>();
  EXPECT_TRUE(parameter.at("trusted").get<bool>()) << what;
  EXPECT_LE(std::abs(error), std::min(4.0 * sigma, tolerance)) << what << " axis " << axis << ": sigma " << sigma;
}

class SimulatedInputTest : public ::testing::TestWithParam<InputCase> {};

TEST_P(SimulatedInputTest, RecoversTheTruthAndTrustsIt) {
  const SimulatedDataSet& d = generalMotionDataSet();
  const std::string output = processDirectory() + GetParam().name + ".json";
  const ToolRun run = runCalibrate(GetParam().arguments(d) + " --json -q -o " + output);
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const nlohmann::json result = readJson(output);
  EXPECT_TRUE(result.at("all_trusted").get<bool>());
  EXPECT_EQ(result.at("sensor"), GetParam().position_sensor ? "global_position" : "global_pose");
  const nlohmann::json& parameters = result.at("parameters");
  const SE3 estimate = extrinsicOf(result);
  const SE3& truth = d.scenario.extrinsic.T_bc;

  // A position sensor has no orientation, so the extrinsic rotation is not a parameter.
  ASSERT_EQ(parameters.contains("extrinsic_rotation"), !GetParam().position_sensor);
  if (!GetParam().position_sensor) {
    const Eigen::Vector3d dphi = rotationError(estimate, truth);
    for (int axis = 0; axis < 3; ++axis) expectRecovered(parameters["extrinsic_rotation"], axis, dphi(axis), "rotation");
  }
  const Eigen::Vector3d dr = estimate.translation() - truth.translation();
  for (int axis = 0; axis < 3; ++axis) expectRecovered(parameters["extrinsic_translation"], axis, dr(axis), "translation");
  const double dtau = result.at("timeshift_sensor_body").get<double>() - d.scenario.extrinsic.tau_bc_s;
  expectRecovered(parameters["time_offset"], 0, dtau, "time offset");

  // Every sample of both streams was read and reached the calibrator (no silent loss).
  const nlohmann::json& counts = result.at("calibrator_counts");
  EXPECT_EQ(counts.at("local_accepted").get<std::size_t>(), d.data.local_poses.size());
  const std::size_t global_samples = GetParam().position_sensor ? d.data.global_positions.size() : d.data.global_poses.size();
  EXPECT_EQ(result.at("input").at("global").at("used").get<std::size_t>(), global_samples);
}

INSTANTIATE_TEST_SUITE_P(EveryInputType, SimulatedInputTest, ::testing::ValuesIn(inputCases()),
                         [](const ::testing::TestParamInfo<InputCase>& instance) { return instance.param.name; });

TEST(SplitHalfCheckTest, FlagsAnUnderstatedNoise) {
  // GPS positions of 2 cm noise calibrated with every level understated: the GPS at 1 mm, the
  // odometry's walk at 0.1 mrad and 0.2 mm per sqrt(s). Each half looks many times more precise than
  // it is, the halves disagree by many of those sigmas, and the lever arm is not trusted. (The GPS
  // level alone understated is not enough: the odometry's walk at its default then dominates the
  // lever arm's uncertainty, and with the odometry's scale estimated the estimate stays within it.)
  const SimulatedDataSet& d = generalMotionDataSet();
  const std::string output = processDirectory() + "understated_noise.json";
  const ToolRun run = runCalibrate("--local " + d.local_tum + " --global-position " + d.positions +
                                   " --global-translation-noise 0.001 --local-translation-noise 0.0002"
                                   " --local-rotation-noise 0.0001 --json -q -o " + output);
  ASSERT_EQ(run.exit_code, 3) << run.out;
  const nlohmann::json result = readJson(output);
  const nlohmann::json& translation = result.at("parameters").at("extrinsic_translation");
  EXPECT_FALSE(translation.at("trusted").get<bool>());
  EXPECT_NE(translation.at("reason").get<std::string>().find("two halves of the recording disagree"), std::string::npos);
  EXPECT_NE(result.at("consistency_check").get<std::string>().find("split-half distances"), std::string::npos);
}

// The same data without any noise option: the levels come from the data (2 cm GPS noise in the
// simulation), so the lever arm is trusted and recovered, and the halves agree.
TEST(SplitHalfCheckTest, NoiseEstimatedFromTheDataPassesIt) {
  const SimulatedDataSet& d = generalMotionDataSet();
  const std::string output = processDirectory() + "estimated_noise.json";
  const ToolRun run = runCalibrate("--local " + d.local_tum + " --global-position " + d.positions + " --json -q -o " + output);
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const nlohmann::json result = readJson(output);
  EXPECT_EQ(result.at("noise_levels").at("source"), "estimated from the data");
  EXPECT_NEAR(result.at("noise_levels").at("global_translation_m").get<double>(), 0.02, 0.005);
  const nlohmann::json& translation = result.at("parameters").at("extrinsic_translation");
  EXPECT_TRUE(translation.at("trusted").get<bool>()) << translation.at("reason");
  const SE3 T_bc = extrinsicOf(result);
  for (int axis = 0; axis < 3; ++axis) {
    expectRecovered(translation, axis, T_bc.translation()(axis) - d.scenario.extrinsic.T_bc.translation()(axis), "lever arm");
  }
}

TEST(SplitHalfCheckTest, CanBeSwitchedOff) {
  const SimulatedDataSet& d = generalMotionDataSet();
  const std::string output = processDirectory() + "no_check.json";
  const ToolRun run = runCalibrate("--local " + d.local_tum + " --global-position " + d.positions +
                                   " --no-consistency-check --json -q -o " + output);
  ASSERT_EQ(run.exit_code, 0) << run.out;
  EXPECT_EQ(readJson(output).at("consistency_check"), "not checked: --no-consistency-check");
}

// A solve stopped by --max-iterations while still descending trusts nothing and says why and what
// to do; with the default limit the same data are trusted (RecoversTheTruthAndTrustsIt, TumFiles).
TEST(SolverLimitTest, TooFewIterationsTrustNothingAndSayWhy) {
  const SimulatedDataSet& d = generalMotionDataSet();
  const std::string output = processDirectory() + "max_iterations.json";
  const ToolRun run = runCalibrate("--local " + d.local_tum + " --global " + d.global_tum +
                                   " --max-iterations 1 --json -q -o " + output);
  ASSERT_EQ(run.exit_code, 3) << run.out;
  const nlohmann::json result = readJson(output);
  EXPECT_FALSE(result.at("all_trusted").get<bool>());
  for (const auto& [name, parameter] : result.at("parameters").items()) {
    EXPECT_FALSE(parameter.at("trusted").get<bool>()) << name;
    EXPECT_NE(parameter.at("reason").get<std::string>().find("did not converge in 1 iterations"), std::string::npos)
        << name << ": " << parameter.at("reason");
    EXPECT_NE(parameter.at("advice").get<std::string>().find("--max-iterations"), std::string::npos) << name;
  }
}

}  // namespace
}  // namespace obscal::test
