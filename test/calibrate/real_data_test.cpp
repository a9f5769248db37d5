// obscal_calibrate on data recorded by others (../shared/data, SOURCES.md there), against what is
// known about each data set. These tests assert the known facts, not the tool's current output.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "obscal/io/pose_files.h"
#include "process_directory.h"
#include "relative_motion_fit.h"
#include "result_file.h"
#include "shared_data.h"
#include "tool_run.h"

namespace obscal::test {
namespace {

const std::string kEvo = sharedDataDir() + "/evo/";

nlohmann::json calibrate(const std::string& arguments, const std::string& name, int* exit_code) {
  const std::string output = processDirectory() + name + ".json";
  const ToolRun run = runCalibrate(arguments + " --json -q -o " + output);
  *exit_code = run.exit_code;
  if (run.exit_code != 0 && run.exit_code != 3) {
    ADD_FAILURE() << run.out;
    return {};
  }
  return readJson(output);
}

// EuRoC V1_02: a VIO estimate of the IMU pose against the Vicon ground truth of the same IMU.
// Known (SOURCES.md): the extrinsic is close to identity (well under 1 deg, a few cm) and the time
// offset about 1 ms or less; the world frames differ (the tool estimates that alignment).
TEST(RealDataTest, EurocV102EstimateAgainstGroundTruthIsNearIdentity) {
  OBSCAL_REQUIRE_SHARED_FILE(kEvo + "V102.txt");
  OBSCAL_REQUIRE_SHARED_FILE(kEvo + "V102_groundtruth.csv");
  int exit_code = -1;
  const nlohmann::json r =
      // --skip-invalid: the VIO file repeats 4 stamps with different poses (the first is kept).
      calibrate("--local " + kEvo + "V102.txt --global " + kEvo + "V102_groundtruth.csv --skip-invalid", "v102",
                &exit_code);
  ASSERT_FALSE(r.is_null());
  ASSERT_TRUE(r.at("valid").get<bool>());
  const SE3 T_bc = extrinsicOf(r);
  // A relative-motion hand-eye fit of these files gives 0.17-0.35 deg (increments of 0.5-2 s); the
  // issue's bar is 0.3 deg. The VIO's translation directions disagree with its rotations by ~1.5 deg,
  // which the calibrator detects and models (docs/calibrator.md, "Odometry translation frame").
  const Eigen::Vector3d dphi = T_bc.rotation().Log();
  EXPECT_LT(dphi.norm() * 180.0 / M_PI, 0.3);
  EXPECT_LT(T_bc.translation().norm(), 0.05);
  // Trusted only with a sigma that covers the error. Identity is known only to "well under 1 deg"
  // (the ground truth's IMU frame comes from EuRoC's own Vicon-to-IMU calibration, the VIO's from
  // its camera-IMU calibration), and the data put the rotation about y near +0.1 deg: both halves
  // of the recording agree on it, and the relative-motion fit of 0.5 s increments (the issue's
  // baseline, relative_motion_fit.h: no noise model, no code shared with the calibrator) gives
  // (-0.14, 0.07, 0.06) deg, where the calibrator gives (-0.08, 0.11, 0.03) deg at sigma
  // (0.04, 0.025, 0.027) deg. The estimate must lie within 3 reported sigma per axis of that
  // independent estimate.
  const nlohmann::json& rotation = r.at("parameters").at("extrinsic_rotation");
  if (rotation.at("trusted").get<bool>()) {
    io::ReadOptions read;
    read.skip_invalid_lines = true;
    const Trajectory local(io::readPoseFile(kEvo + "V102.txt", io::PoseFileFormat::kAuto, read));
    const Trajectory global(io::readPoseFile(kEvo + "V102_groundtruth.csv", io::PoseFileFormat::kAuto, read));
    const Eigen::Vector3d reference = relativeMotionFit(local, global, 0.0, {0.5}).rotation().Log();
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_LT(std::abs(dphi(axis) - reference(axis)), 3.0 * rotation.at("stddev")[axis].get<double>())
          << "axis " << axis << ": estimate " << dphi.transpose() << ", relative-motion fit " << reference.transpose();
    }
  }
  EXPECT_EQ(r.at("noise_levels").at("source"), "estimated from the data");
  EXPECT_LT(std::abs(r.at("timeshift_sensor_body").get<double>()), 0.002);
}

struct TumPose {
  double t = 0.0;
  Eigen::Matrix3d C;
};

std::vector<TumPose> readTumRotations(const std::string& path) {
  std::vector<TumPose> poses;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    double t, x, y, z, qx, qy, qz, qw;
    if (line.empty() || line[0] == '#') continue;
    if (std::sscanf(line.c_str(), "%lf %lf %lf %lf %lf %lf %lf %lf", &t, &x, &y, &z, &qx, &qy, &qz, &qw) != 8) continue;
    poses.push_back({t, Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix()});
  }
  return poses;
}

// TUM RGB-D fr1/xyz: the camera mostly translates, with little rotation, and the lever arm is seen
// only through the rotation. Lower bound on its standard deviation: the global positions
// r_ac_k = r_ab_k + C_ab_k r_cb_b with every body position known up to one constant offset (the best
// case; every other unknown only adds uncertainty) give the information
// sum_k (C_ab_k - mean)^T (C_ab_k - mean) / sigma^2, sigma the global position noise the tool
// assumes. The translation may be trusted only if its reported sigma respects that bound; if the
// bound alone exceeds the tolerance it must be untrusted.
TEST(RealDataTest, Freiburg1XyzTranslationIsNotOverclaimed) {
  OBSCAL_REQUIRE_SHARED_FILE(kEvo + "freiburg1_xyz-rgbdslam.txt");
  OBSCAL_REQUIRE_SHARED_FILE(kEvo + "freiburg1_xyz-groundtruth.txt");
  const double sigma_m = 0.005;
  int exit_code = -1;
  const nlohmann::json r = calibrate("--local " + kEvo + "freiburg1_xyz-rgbdslam.txt --global " + kEvo +
                                         "freiburg1_xyz-groundtruth.txt --global-translation-noise " +
                                         std::to_string(sigma_m),
                                     "fr1_xyz", &exit_code);
  ASSERT_FALSE(r.is_null());
  ASSERT_TRUE(r.at("valid").get<bool>());
  const Eigen::Matrix3d C_bc = extrinsicOf(r).rotation().matrix();
  const double local_begin = r["input"]["local"]["span_s"][0].get<double>();
  const double local_end = r["input"]["local"]["span_s"][1].get<double>();
  std::vector<Eigen::Matrix3d> C_ab;
  for (const TumPose& p : readTumRotations(kEvo + "freiburg1_xyz-groundtruth.txt")) {
    if (p.t >= local_begin && p.t <= local_end) C_ab.push_back(p.C * C_bc.transpose());
  }
  ASSERT_GT(C_ab.size(), 1000u);
  Eigen::Matrix3d mean = Eigen::Matrix3d::Zero();
  for (const Eigen::Matrix3d& C : C_ab) mean += C / static_cast<double>(C_ab.size());
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  for (const Eigen::Matrix3d& C : C_ab) information += (C - mean).transpose() * (C - mean) / (sigma_m * sigma_m);
  const Eigen::Matrix3d bound = information.inverse();

  const nlohmann::json& translation = r["parameters"]["extrinsic_translation"];
  const double tolerance = translation["tolerance"].get<double>();
  bool bound_exceeds_tolerance = false;
  for (int axis = 0; axis < 3; ++axis) {
    const double lower = std::sqrt(bound(axis, axis));
    bound_exceeds_tolerance = bound_exceeds_tolerance || lower > tolerance;
    const nlohmann::json& sigma = translation["stddev"][axis];
    if (!sigma.is_null()) {
      EXPECT_GE(sigma.get<double>(), lower * (1.0 - 1e-6)) << "axis " << axis;
    }
  }
  if (bound_exceeds_tolerance) {
    EXPECT_FALSE(translation["trusted"].get<bool>());
    EXPECT_EQ(exit_code, 3);
  }
  // Same camera: the rotation is near identity.
  EXPECT_LT(extrinsicOf(r).rotation().Log().norm() * 180.0 / M_PI, 2.0);
}

// TUM fr1/xyz with the defaults (noise levels from the data): the same camera, so identity is the
// truth to about a degree. Issue 10: the rotation within its reported 3 sigma of identity on every
// axis, and trusted only if that sigma is inside the tolerance. Sessions 10-11 put x 4.3 sigma off.
TEST(RealDataTest, Freiburg1XyzRotationIsWithinThreeSigmaOfIdentity) {
  OBSCAL_REQUIRE_SHARED_FILE(kEvo + "freiburg1_xyz-rgbdslam.txt");
  OBSCAL_REQUIRE_SHARED_FILE(kEvo + "freiburg1_xyz-groundtruth.txt");
  int exit_code = -1;
  const nlohmann::json r = calibrate("--local " + kEvo + "freiburg1_xyz-rgbdslam.txt --global " + kEvo +
                                         "freiburg1_xyz-groundtruth.txt",
                                     "fr1_xyz_defaults", &exit_code);
  ASSERT_FALSE(r.is_null());
  ASSERT_TRUE(r.at("valid").get<bool>());
  const Eigen::Vector3d phi = extrinsicOf(r).rotation().Log();
  const nlohmann::json& rotation = r["parameters"]["extrinsic_rotation"];
  const double tolerance = rotation["tolerance"].get<double>();
  for (int axis = 0; axis < 3; ++axis) {
    const double sigma = rotation.at("stddev")[axis].get<double>();
    EXPECT_LT(std::abs(phi(axis)), 3.0 * sigma) << "axis " << axis;
    if (rotation["trusted"].get<bool>()) EXPECT_LT(sigma, tolerance) << "axis " << axis;
  }
}

// evo's tf_example.bag: /tf odom -> base_footprint and /tf_static base_footprint -> base_link
// (identity). The same tf stream as local (odom -> base_footprint) and as global (odom -> base_link,
// joined through the static transform) differ exactly by that identity, so the extrinsic must come
// out identity and the time offset zero to numerical precision. The robot drives on the ground with
// yaw only: the lever arm along the vertical is unobservable and must be untrusted (exit 3).
TEST(RealDataTest, TfBagAgainstItselfGivesIdentity) {
  OBSCAL_REQUIRE_SHARED_FILE(kEvo + "tf_example.bag");
  int exit_code = -1;
  const nlohmann::json r = calibrate("--bag " + kEvo +
                                         "tf_example.bag --local-topic /tf --local-parent-frame odom "
                                         "--local-child-frame base_footprint --global-topic /tf "
                                         "--global-parent-frame odom --global-child-frame base_link",
                                     "tf_example", &exit_code);
  ASSERT_FALSE(r.is_null());
  EXPECT_EQ(exit_code, 3);
  EXPECT_EQ(r["input"]["local"]["used"].get<int>(), 517);
  const SE3 T_bc = extrinsicOf(r);
  EXPECT_LT(T_bc.rotation().Log().norm(), 1e-6);
  EXPECT_LT(T_bc.translation().norm(), 1e-6);
  EXPECT_LT(std::abs(r.at("timeshift_sensor_body").get<double>()), 1e-6);
  const nlohmann::json& translation = r["parameters"]["extrinsic_translation"];
  EXPECT_FALSE(translation["trusted"].get<bool>());
  ASSERT_EQ(translation["unobservable_directions_body"].size(), 1u);
  EXPECT_NEAR(std::abs(translation["unobservable_directions_body"][0][2].get<double>()), 1.0, 1e-3);
}

}  // namespace
}  // namespace obscal::test
