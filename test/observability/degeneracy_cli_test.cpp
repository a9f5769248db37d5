// End-to-end tests of the obscal_degeneracy executable: exit codes, the named unobservable
// direction, the JSON schema of docs/degeneracy.md, and runs on real data (EuRoC, TUM, a ROS bag).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <tuple>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "analytic_motions.h"
#include "run_command.h"
#include "shared_data.h"
#include "unique_temp_path.h"

namespace obscal::test {
namespace {

ToolRun runTool(const std::string& arguments) { return runCommand(OBSCAL_DEGENERACY_EXE, arguments); }

nlohmann::json runJson(const std::string& arguments, int expected_exit) {
  const ToolRun run = runTool(arguments + " --json");
  EXPECT_EQ(run.exit_code, expected_exit) << run.out;
  return nlohmann::json::parse(run.out);
}

// A TUM file of an analytic motion over 20 s, written with full precision.
std::string writeTum(const std::string& name, const AnalyticMotion& motion, int poses = 401) {
  const std::string path = uniqueTempPath(name);
  std::ofstream out(path);
  for (const MotionSample& s : motion.sample(20.0, poses)) {
    const Eigen::Quaterniond q = s.T_ab.rotation().quaternion();
    const Eigen::Vector3d& r = s.T_ab.translation();
    char line[512];
    std::snprintf(line, sizeof(line), "%.9f %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", 100.0 + toSeconds(s.t_ns),
                  r.x(), r.y(), r.z(), q.x(), q.y(), q.z(), q.w());
    out << line;
  }
  return path;
}

const std::string kData = sharedDataDir();

// Planar driving: rotation about the vertical only, translation in the ground plane.
TEST(DegeneracyCliTest, PlanarTrajectoryNamesVerticalTranslation) {
  const std::string path =
      writeTum("planar.tum", {oneAxisRotation(SO3::Identity(), Eigen::Vector3d::UnitZ(), 0.3, 0.4),
                              wavyTranslation(Eigen::Vector3d(1.0, 2.0, 0.5), Eigen::Vector3d(1.0, 1.0, 0.0))});
  const nlohmann::json j = runJson("--sensors A --trajectory " + path, 3);
  const nlohmann::json& t = j["overall"]["calibration"]["extrinsic_translation"];
  EXPECT_EQ(t["verdict"], "unobservable");
  ASSERT_EQ(t["unobservable_directions"].size(), 1u);
  EXPECT_NEAR(std::abs(t["unobservable_directions"][0][2].get<double>()), 1.0, 1e-9);
  EXPECT_TRUE(t["standard_deviation"][2].is_null());
  EXPECT_EQ(j["overall"]["calibration"]["extrinsic_rotation"]["verdict"], "observable");
  EXPECT_EQ(j["overall"]["motion_classes"][0], "one_axis_rotation");
  EXPECT_EQ(t["causes"][0]["advice"], "rotate about a second axis");
  // The text report names it too.
  const ToolRun text = runTool("--sensors A --trajectory " + path);
  EXPECT_EQ(text.exit_code, 3);
  EXPECT_NE(text.out.find("unobservable along (0.000, 0.000, 1.000)"), std::string::npos) << text.out;
}

// A car-like drive (yaw, roll and pitch of 0.3 deg) at 200 Hz: the tool models the odometry as the
// calibrator's random walk by default, and the lever-arm height is weak; --exact-odometry gives the
// old answer, "observable", from information the odometry does not have.
TEST(DegeneracyCliTest, OdometryNoiseIsModelledByDefault) {
  const double tilt = 0.3 * M_PI / 180.0;
  const AnalyticMotion drive{
      [tilt](double t) {
        const auto C = [tilt](double s) {
          return SO3::Exp(Eigen::Vector3d(0.0, 0.0, 0.3 * s + 0.4 * std::sin(0.5 * s))) *
                 SO3::Exp(Eigen::Vector3d(tilt * std::sin(0.7 * s + 0.3), tilt * std::sin(0.45 * s + 1.1), 0.0));
        };
        constexpr double h = 1e-4;
        return RotationState{C(t), (C(t - h).inverse() * C(t + h)).Log() / (2.0 * h)};
      },
      wavyTranslation(Eigen::Vector3d(1.0, 2.0, 0.5), Eigen::Vector3d(1.0, 1.0, 0.0))};
  const std::string path = writeTum("drive.tum", drive, 4001);
  const std::string args = "--sensors B --trajectory " + path + " --global-translation-noise 0.002";
  const nlohmann::json noisy = runJson(args, 3);
  EXPECT_EQ(noisy["overall"]["calibration"]["extrinsic_translation"]["verdict"], "weakly_observable");
  EXPECT_GT(noisy["overall"]["calibration"]["extrinsic_translation"]["standard_deviation"][2].get<double>(), 0.02);
  EXPECT_EQ(noisy["odometry_noise"]["rotation_rad_per_sqrt_s"], 0.001);  // the calibrator's defaults
  EXPECT_EQ(noisy["odometry_noise"]["translation_m_per_sqrt_s"], 0.002);
  EXPECT_EQ(noisy["odometry_noise"]["scale_estimated"], true);  // as the calibrator's default
  EXPECT_NE(noisy["assumptions"].dump().find("random walk"), std::string::npos) << noisy["assumptions"].dump();
  const nlohmann::json exact = runJson(args + " --exact-odometry", 0);
  EXPECT_EQ(exact["overall"]["calibration"]["extrinsic_translation"]["verdict"], "observable");
  EXPECT_EQ(exact["odometry_noise"]["rotation_rad_per_sqrt_s"], 0.0);
  EXPECT_EQ(exact["odometry_noise"]["scale_estimated"], false);
  // A known scale only adds information.
  const nlohmann::json metric = runJson(args + " --metric-odometry", 3);
  EXPECT_EQ(metric["odometry_noise"]["scale_estimated"], false);
  EXPECT_LE(metric["overall"]["calibration"]["extrinsic_translation"]["standard_deviation"][2].get<double>(),
            noisy["overall"]["calibration"]["extrinsic_translation"]["standard_deviation"][2].get<double>());
  // A larger random walk only weakens it further.
  const nlohmann::json worse = runJson(args + " --local-translation-noise 0.02 --local-rotation-noise 0.01", 3);
  EXPECT_GT(worse["overall"]["calibration"]["extrinsic_translation"]["standard_deviation"][2].get<double>(),
            noisy["overall"]["calibration"]["extrinsic_translation"]["standard_deviation"][2].get<double>());
  EXPECT_EQ(runTool(args + " --exact-odometry --local-rotation-noise 0.01").exit_code, 2);
}

TEST(DegeneracyCliTest, GeneralMotionIsObservableInEveryWindow) {
  const std::string path = writeTum("general.tum", {generalRotation(), wavyTranslation(Eigen::Vector3d(1.0, 2.0, 0.5))});
  for (const char* config : {"A", "B"}) {
    const nlohmann::json j = runJson(std::string("--sensors ") + config + " --trajectory " + path + " --window-duration 10", 0);
    EXPECT_EQ(j["overall"]["nullity"], 0);
    EXPECT_EQ(j["windows"].size(), 2u);
    for (const nlohmann::json& w : j["windows"]) EXPECT_TRUE(w["all_observable"]) << w.dump();
  }
  const nlohmann::json b = runJson("--sensors B --trajectory " + path, 0);
  EXPECT_EQ(b["overall"]["calibration"]["extrinsic_rotation"]["verdict"], "not_applicable");
}

TEST(DegeneracyCliTest, BadInputExitsTwoWithTheReason) {
  const ToolRun missing = runTool("--sensors A --trajectory /nonexistent/traj.tum");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.out.find("/nonexistent/traj.tum"), std::string::npos) << missing.out;

  const std::string garbage = uniqueTempPath("garbage.tum");
  std::ofstream(garbage) << "0 1 2 3 0 0 0 1\n1 not a number here 0 0 1\n";
  const ToolRun bad_line = runTool("--sensors A --trajectory " + garbage);
  EXPECT_EQ(bad_line.exit_code, 2);
  EXPECT_NE(bad_line.out.find(garbage + ":2"), std::string::npos) << bad_line.out;

  EXPECT_EQ(runTool("--sensors Z --trajectory " + garbage).exit_code, 2);
  EXPECT_EQ(runTool("--sensors A").exit_code, 2);
  EXPECT_EQ(runTool("--sensors A --no-such-flag").exit_code, 2);
}

// The spellings docs/degeneracy.md showed before the shared vocabulary (docs/naming.md) still work:
// the same report as the new spellings (in their units: deg -> rad, ms -> s), with a note each.
TEST(DegeneracyCliTest, DeprecatedSpellingsGiveTheSameReportWithANote) {
  const std::string path = writeTum("deprecated.tum", {generalRotation(), wavyTranslation(Eigen::Vector3d(1.0, 2.0, 0.5))});
  const std::string config = uniqueTempPath("degeneracy_options.yaml");
  std::ofstream(config) << "sensors: B\ntranslation-tolerance-m: 0.03\n";
  char rotation_rad[32];  // 0.6 deg, as the old option's conversion gives it
  std::snprintf(rotation_rad, sizeof(rotation_rad), "%.17g", 0.6 * (M_PI / 180.0));
  const ToolRun old_run = runTool("--config A --trajectory " + path + " --tol-time-ms 4 --tol-rotation-deg 0.7 " +
                                  "--tol-translation-m 0.03 --sigma-rotation-deg 0.6 --sigma-position-m 0.02 " +
                                  "--time-offset 0.01 --extrinsic '0 0 0.1 0 0 0 1' --window 10 --json");
  const ToolRun new_run = runTool("--sensors A --trajectory " + path + " --time-offset-tolerance-s 0.004 " +
                                  "--rotation-tolerance-deg 0.7 --translation-tolerance-m 0.03 " +
                                  "--global-rotation-noise " + rotation_rad + " --global-translation-noise 0.02 " +
                                  "--initial-time-offset 0.01 --initial-extrinsic 0 0 0.1 0 0 0 1 --window-duration 10 --json");
  ASSERT_EQ(old_run.exit_code, new_run.exit_code) << old_run.out;
  const std::size_t json_start = old_run.out.find("\n{");
  ASSERT_NE(json_start, std::string::npos) << old_run.out;
  EXPECT_EQ(nlohmann::json::parse(old_run.out.substr(json_start)), nlohmann::json::parse(new_run.out));
  EXPECT_EQ(nlohmann::json::parse(new_run.out)["tolerances"]["time_s"], 0.004);
  for (const char* note : {"--config A is deprecated; use --sensors A", "--tol-time-ms is deprecated",
                           "--sigma-rotation-deg is deprecated; use --global-rotation-noise (in rad)",
                           "--window is deprecated; use --window-duration"}) {
    EXPECT_NE(old_run.out.find(note), std::string::npos) << note << "\n" << old_run.out;
  }
  // --config now names a YAML file of options, as in the other tools.
  const nlohmann::json from_file = runJson("--config " + config + " --trajectory " + path, 0);
  EXPECT_EQ(from_file["configuration"], "B");
  EXPECT_EQ(from_file["tolerances"]["translation_m"], 0.03);
}

TEST(DegeneracyCliTest, EurocGroundTruthIsObservable) {
  OBSCAL_REQUIRE_SHARED_FILE(kData + "/evo/V102_groundtruth.csv");
  const nlohmann::json j = runJson("--sensors A --trajectory " + kData + "/evo/V102_groundtruth.csv --window-duration 30", 0);
  EXPECT_EQ(j["input"]["format"], "euroc");
  EXPECT_EQ(j["overall"]["nullity"], 0);
  EXPECT_EQ(j["overall"]["motion_classes"][0], "general");
}

// freiburg1_xyz: mostly translation with little rotation. The lever arm is seen only through the
// rotation, so its marginal standard deviation can be no smaller than the bound from the position
// rows with everything but the body position known: sqrt([sum_k (C_k - Cbar)^T (C_k - Cbar)]^-1_ii)
// sigma. The tool must never call an axis observable that this bound already puts above tolerance,
// and its stated std must respect the bound.
TEST(DegeneracyCliTest, TumTranslationIsNotOverclaimed) {
  OBSCAL_REQUIRE_SHARED_FILE(kData + "/evo/freiburg1_xyz-groundtruth.txt");
  const std::string path = kData + "/evo/freiburg1_xyz-groundtruth.txt";
  for (const std::string& noise : {std::string("--global-translation-noise 0.01"), std::string("--global-translation-noise 0.05 --stride 10")}) {
    const std::string args = "--sensors A --trajectory " + path + " " + noise;
    const ToolRun run = runTool(args + " --json");
    ASSERT_TRUE(run.exit_code == 0 || run.exit_code == 3) << run.out;
    const nlohmann::json j = nlohmann::json::parse(run.out);
    const double sigma = noise.find("0.05") != std::string::npos ? 0.05 : 0.01;
    const int stride = noise.find("--stride 10") != std::string::npos ? 10 : 1;

    std::ifstream in(path);
    std::string line;
    std::vector<Eigen::Matrix3d> C;
    int index = 0;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      double t, x, y, z, qx, qy, qz, qw;
      if (std::sscanf(line.c_str(), "%lf %lf %lf %lf %lf %lf %lf %lf", &t, &x, &y, &z, &qx, &qy, &qz, &qw) != 8) continue;
      if (index++ % stride == 0) C.push_back(Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix());
    }
    Eigen::Matrix3d mean = Eigen::Matrix3d::Zero();
    for (const Eigen::Matrix3d& c : C) mean += c / static_cast<double>(C.size());
    Eigen::Matrix3d info = Eigen::Matrix3d::Zero();
    for (const Eigen::Matrix3d& c : C) info += (c - mean).transpose() * (c - mean) / (sigma * sigma);
    const Eigen::Matrix3d bound = info.inverse();

    const nlohmann::json& t = j["overall"]["calibration"]["extrinsic_translation"];
    const double tolerance = t["tolerance"];
    bool bound_exceeds = false;
    for (int i = 0; i < 3; ++i) {
      const double lower = std::sqrt(bound(i, i));
      bound_exceeds = bound_exceeds || lower > tolerance;
      if (!t["standard_deviation"][i].is_null()) {
        EXPECT_GE(t["standard_deviation"][i].get<double>(), lower * (1.0 - 1e-6)) << noise << " axis " << i;
      }
    }
    if (bound_exceeds) {
      EXPECT_NE(t["verdict"], "observable") << noise;
      EXPECT_EQ(run.exit_code, 3) << noise;
    }
  }
}

// A real ROS bag: Jackal wheel odometry (nav_msgs/Odometry) is planar, so the vertical lever arm
// is structurally unobservable.
TEST(DegeneracyCliTest, BagOdometryTopicIsPlanar) {
  OBSCAL_REQUIRE_SHARED_FILE(kData + "/robot_localization/test2.bag");
  const nlohmann::json j =
      runJson("--sensors A --bag " + kData + "/robot_localization/test2.bag --topic /jackal_velocity_controller/odom", 3);
  const nlohmann::json& t = j["overall"]["calibration"]["extrinsic_translation"];
  EXPECT_EQ(t["verdict"], "unobservable");
  ASSERT_EQ(t["unobservable_directions"].size(), 1u);
  EXPECT_NEAR(std::abs(t["unobservable_directions"][0][2].get<double>()), 1.0, 1e-6);
  const ToolRun bad_topic = runTool("--sensors A --bag " + kData + "/robot_localization/test2.bag --topic /nope");
  EXPECT_EQ(bad_topic.exit_code, 2);
  EXPECT_NE(bad_topic.out.find("/nope"), std::string::npos) << bad_topic.out;
}

// The same Jackal drive as IMU + wheel odometry (F, the IMU trajectory taken as the odometry's poses):
// the vertical lever arm is held, exactly the one direction (issue 12: planar driving).
TEST(DegeneracyCliTest, BagOdometryTopicAsImuPlusOdometryHoldsTheVerticalLeverArm) {
  OBSCAL_REQUIRE_SHARED_FILE(kData + "/robot_localization/test2.bag");
  const nlohmann::json j = runJson(
      "--sensors F --bag " + kData + "/robot_localization/test2.bag --topic /jackal_velocity_controller/odom", 3);
  const nlohmann::json& t = j["overall"]["calibration"]["extrinsic_translation"];
  EXPECT_EQ(t["verdict"], "unobservable");
  ASSERT_EQ(t["unobservable_directions"].size(), 1u);
  EXPECT_NEAR(std::abs(t["unobservable_directions"][0][2].get<double>()), 1.0, 1e-6);
  EXPECT_NE(j["overall"]["calibration"]["extrinsic_rotation"]["verdict"], "unobservable");
  EXPECT_NE(j["overall"]["calibration"]["time_offset"]["verdict"], "unobservable");
}

TEST(DegeneracyCliTest, ImuCameraStatesItsAssumptions) {
  const std::string path = writeTum("general_c.tum", {generalRotation(), wavyTranslation(Eigen::Vector3d(1.0, 2.0, 0.5))});
  const nlohmann::json j = runJson("--sensors C --trajectory " + path, 0);
  EXPECT_EQ(j["overall"]["nullity"], 4);  // position and yaw
  EXPECT_EQ(j["overall"]["vins_cases"][0], "general");
  bool states_imu = false;
  for (const nlohmann::json& a : j["assumptions"]) states_imu = states_imu || a.get<std::string>().find("IMU") != std::string::npos;
  EXPECT_TRUE(states_imu);
}

// The IMU configurations D, E, F (Table 2): planar driving leaves the lever arm along the vertical
// rotation axis unobservable with every second sensor; the odometry (F) adds only the world's yaw and
// position, which are no calibration parameter; general motion determines every calibration block
// (with 1 mrad / 1 mm per measurement: F's increments at 20 Hz carry little motion each, and with the
// default 1 cm they leave every block weakly observable, which the tool says).
TEST(DegeneracyCliTest, ImuConfigurationsNameTheVerticalLeverArmOfPlanarDriving) {
  const std::string planar =
      writeTum("planar_imu.tum", {oneAxisRotation(SO3::Identity(), Eigen::Vector3d::UnitZ(), 0.3, 0.4),
                                  wavyTranslation(Eigen::Vector3d(1.0, 2.0, 0.5), Eigen::Vector3d(1.0, 1.0, 0.0))});
  const std::string general =
      writeTum("general_imu.tum", {generalRotation(), wavyTranslation(Eigen::Vector3d(1.0, 2.0, 0.5))});
  for (const auto& [config, planar_nullity, general_nullity] :
       std::vector<std::tuple<std::string, int, int>>{{"D", 1, 0}, {"E", 1, 0}, {"F", 5, 4}}) {
    SCOPED_TRACE(config);
    const std::string noise = " --global-rotation-noise 0.001 --global-translation-noise 0.001";
    const nlohmann::json j = runJson("--sensors " + config + " --trajectory " + planar + noise, 3);
    EXPECT_EQ(j["configuration"], config);
    EXPECT_EQ(j["overall"]["nullity"], planar_nullity);
    const nlohmann::json& t = j["overall"]["calibration"]["extrinsic_translation"];
    EXPECT_EQ(t["verdict"], "unobservable");
    ASSERT_EQ(t["unobservable_directions"].size(), 1u);
    EXPECT_NEAR(std::abs(t["unobservable_directions"][0][2].get<double>()), 1.0, 1e-6);
    EXPECT_EQ(t["causes"][0]["advice"], "rotate about a second axis");
    EXPECT_NE(j["overall"]["calibration"]["time_offset"]["verdict"], "unobservable");
    if (config != "E") {
      EXPECT_EQ(j["overall"]["calibration"]["extrinsic_rotation"]["verdict"], "observable");
    }
    EXPECT_FALSE(j.contains("odometry_noise"));  // the IMU is the process model, not odometry
    const nlohmann::json g = runJson("--sensors " + config + " --trajectory " + general + noise, 0);
    EXPECT_EQ(g["overall"]["nullity"], general_nullity);
    EXPECT_TRUE(g["all_observable"]);
  }
}

}  // namespace
}  // namespace obscal::test
