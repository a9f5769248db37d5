// The camera pose from one image of a target (docs/derivations.md (D111)): exact without noise for
// every camera model, within its covariance with noise, the covariance honest over Monte Carlo draws
// (NEES), and each refusal on an image made to cause it.
#include "obscal/initialization/target_pose.h"

#include <array>
#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "expect_invalid_argument.h"
#include "obscal/core/errors.h"
#include "target_views.h"

namespace obscal {
namespace {

struct View {
  std::string name;
  double distance_m;
  Eigen::Vector3d tilt;
};

// Frontal, 45 deg oblique, close, far; the 6 x 6 AprilGrid (0.66 m) fills EuRoC's image at 0.75 m.
std::vector<View> views() {
  return {{"frontal", 1.2, Eigen::Vector3d(0.0, 0.0, 0.3)},
          {"45 deg oblique", 1.5, Eigen::Vector3d(M_PI / 4, 0.0, 0.0)},
          {"oblique about two axes", 1.3, Eigen::Vector3d(0.4, -0.5, 2.5)},
          {"close", 0.8, Eigen::Vector3d(-0.2, 0.15, -0.4)},
          {"far", 3.0, Eigen::Vector3d(0.3, 0.3, 0.0)}};
}

// The pose from one image of the camera at `truth` with pixel noise sigma per axis, estimated with
// that sigma.
TargetPose noisyPose(const CalibrationTarget& target, const PinholeCamera& camera, const SE3& truth, double sigma,
                     std::mt19937& rng) {
  TargetPoseOptions options;
  options.pixel_sigma_px = sigma;
  const Eigen::Matrix2d R = sigma * sigma * Eigen::Matrix2d::Identity();
  return estimateTargetPose(test::observeTarget(camera, target, truth, R, rng), target, camera, options);
}

double nees(const TargetPose& estimate, const SE3& truth) {
  const Vector6d e = globalPoseError(estimate.T_tc, truth);
  return e.dot(estimate.covariance.ldlt().solve(e));
}

TEST(TargetPoseTest, RecoversThePoseExactlyWithoutNoise) {
  const CalibrationTarget target = test::testAprilGrid(6, 6);
  for (const PinholeCamera& camera : test::targetTestCameras()) {
    for (const View& v : views()) {
      SCOPED_TRACE(std::string(kalibrName(camera.model())) + ", " + v.name);
      const SE3 truth = test::cameraLookingAtTarget(target, v.distance_m, v.tilt);
      const TargetPose pose = estimateTargetPose(test::observeTarget(camera, target, truth), target, camera);
      ASSERT_TRUE(pose.ok) << pose.reason;
      EXPECT_EQ(pose.corners, target.cornerCount());
      EXPECT_LT(globalPoseError(pose.T_tc, truth).norm(), 1e-9);
      EXPECT_LT(pose.rms_px, 1e-8);
    }
  }
}

// With 0.5 px noise every view's error lies within its covariance: NEES below the 99.9 % point of
// chi-square with 6 dof, and the covariance is that of the noise level (it scales with sigma^2).
TEST(TargetPoseTest, ErrorWithNoiseIsWithinItsCovariance) {
  const CalibrationTarget target = test::testAprilGrid(6, 6);
  const double sigma = 0.5;
  std::mt19937 rng(1412);
  for (const PinholeCamera& camera : test::targetTestCameras()) {
    for (const View& v : views()) {
      SCOPED_TRACE(std::string(kalibrName(camera.model())) + ", " + v.name);
      const SE3 truth = test::cameraLookingAtTarget(target, v.distance_m, v.tilt);
      const auto corners = test::observeTarget(camera, target, truth, sigma * sigma * Eigen::Matrix2d::Identity(), rng);
      TargetPoseOptions options;
      options.pixel_sigma_px = sigma;
      const TargetPose pose = estimateTargetPose(corners, target, camera, options);
      ASSERT_TRUE(pose.ok) << pose.reason;
      EXPECT_LT(nees(pose, truth), 22.458);
      // N rms^2 / sigma^2 is chi-square with 2N - 6 dof: rms = sigma sqrt((2N - 6) / N), within 4 of
      // its standard deviations, rms sqrt(1 / (2 (2N - 6))).
      const double dof = 2.0 * pose.corners - 6.0;
      const double expected_rms = sigma * std::sqrt(dof / pose.corners);
      EXPECT_NEAR(pose.rms_px, expected_rms, 4.0 * expected_rms * std::sqrt(0.5 / dof));
      options.pixel_sigma_px = 2.0 * sigma;
      const TargetPose doubled = estimateTargetPose(corners, target, camera, options);
      EXPECT_LT((doubled.covariance - 4.0 * pose.covariance).norm(), 1e-9 * pose.covariance.norm());
    }
  }
}

// Over 300 noisy draws the mean NEES lies in the 95 % band of a consistent 6-dof estimate,
// 6 +- 1.96 sqrt(12 / 300) = [5.61, 6.39]: a 45 deg oblique view with radtan distortion and a far
// view with the undistorted camera, on a 4 x 4 grid (64 corners) to keep the test fast.
TEST(TargetPoseTest, CovarianceIsHonestOverMonteCarloDraws) {
  const CalibrationTarget target = test::testAprilGrid(4, 4);
  const std::vector<PinholeCamera> cameras = test::targetTestCameras();
  constexpr int kDraws = 300;
  for (const auto& [v, camera] : {std::pair{views()[1], cameras[1]}, std::pair{views()[4], cameras[0]}}) {
    SCOPED_TRACE(v.name);
    const SE3 truth = test::cameraLookingAtTarget(target, v.distance_m, v.tilt);
    std::mt19937 rng(1413);
    double sum = 0.0;
    for (int k = 0; k < kDraws; ++k) {
      const TargetPose pose = noisyPose(target, camera, truth, 0.5, rng);
      ASSERT_TRUE(pose.ok) << pose.reason;
      sum += nees(pose, truth);
    }
    const double half_band = 1.96 * std::sqrt(12.0 / kDraws);
    EXPECT_NEAR(sum / kDraws, 6.0, half_band);
  }
}

TEST(TargetPoseTest, RefusesFewerThanFourCorners) {
  const CalibrationTarget target = test::testAprilGrid(6, 6);
  const PinholeCamera camera = test::targetTestCameras()[0];
  auto corners = test::observeTarget(camera, target, test::cameraLookingAtTarget(target, 1.0, Eigen::Vector3d::Zero()));
  corners.resize(3);
  const TargetPose pose = estimateTargetPose(corners, target, camera);
  EXPECT_FALSE(pose.ok);
  EXPECT_EQ(pose.refusal, TargetPoseRefusal::kTooFewCorners);
  EXPECT_NE(pose.reason.find("3 corners"), std::string::npos) << pose.reason;
}

// One row of the grid: the rotation about it is free.
TEST(TargetPoseTest, RefusesCornersOnALine) {
  const CalibrationTarget target = test::testAprilGrid(6, 6);
  const PinholeCamera camera = test::targetTestCameras()[1];
  const auto all = test::observeTarget(camera, target, test::cameraLookingAtTarget(target, 1.0, {0.2, 0.1, 0.0}));
  std::vector<CornerObservation> row;
  for (const CornerObservation& c : all) {
    if (c.id < target.gridCols()) row.push_back(c);
  }
  ASSERT_EQ(static_cast<int>(row.size()), target.gridCols());
  const TargetPose pose = estimateTargetPose(row, target, camera);
  EXPECT_FALSE(pose.ok);
  EXPECT_EQ(pose.refusal, TargetPoseRefusal::kDegenerate);
}

// Two tags' ids exchanged (a corner on the wrong tag): the pixels cannot be explained.
TEST(TargetPoseTest, RefusesAReprojectionErrorAboveTheLimit) {
  const CalibrationTarget target = test::testAprilGrid(6, 6);
  const PinholeCamera camera = test::targetTestCameras()[1];
  auto corners = test::observeTarget(camera, target, test::cameraLookingAtTarget(target, 1.2, {0.3, -0.2, 0.1}));
  const std::array<int, 4> a = target.aprilTagCorners(0), b = target.aprilTagCorners(14);
  for (CornerObservation& c : corners) {
    for (int k = 0; k < 4; ++k) {
      if (c.id == a[k]) c.id = b[k];
      else if (c.id == b[k]) c.id = a[k];
    }
  }
  const TargetPose pose = estimateTargetPose(corners, target, camera);
  EXPECT_FALSE(pose.ok);
  EXPECT_EQ(pose.refusal, TargetPoseRefusal::kReprojection);
  EXPECT_GT(pose.rms_px, TargetPoseOptions{}.max_rms_px);
  EXPECT_NE(pose.reason.find("reprojection RMS"), std::string::npos) << pose.reason;
}

// A 2 x 2 AprilGrid (0.2 m) at 4 m, turned 0.3 rad: both sides of the planar ambiguity fit within the
// noise. The same view at 1 m is determined.
TEST(TargetPoseTest, RefusesAnAmbiguousPlanarPose) {
  const CalibrationTarget target = test::testAprilGrid(2, 2);
  const PinholeCamera camera = test::targetTestCameras()[1];
  std::mt19937 rng(1414);
  int ambiguous_far = 0, ok_near = 0;
  for (int k = 0; k < 20; ++k) {
    for (const double distance : {4.0, 1.0}) {
      const SE3 truth = test::cameraLookingAtTarget(target, distance, Eigen::Vector3d(0.3, 0.0, 0.0));
      const TargetPose pose = noisyPose(target, camera, truth, 0.5, rng);
      if (distance > 2.0 && pose.refusal == TargetPoseRefusal::kAmbiguous) {
        ++ambiguous_far;
        EXPECT_NE(pose.reason.find("ambiguous"), std::string::npos) << pose.reason;
      }
      if (distance < 2.0 && pose.ok) ++ok_near;
    }
  }
  EXPECT_GE(ambiguous_far, 18);
  EXPECT_EQ(ok_near, 20);
}

// A 3 x 3 AprilGrid (0.32 m) seen frontally from 2 m: the tilt sits at the fold of the cost.
TEST(TargetPoseTest, RefusesAPoseAtTheWeakPerspectiveFold) {
  const CalibrationTarget target = test::testAprilGrid(3, 3);
  const PinholeCamera camera = test::targetTestCameras()[1];
  std::mt19937 rng(1416);
  int fold = 0;
  const SE3 truth = test::cameraLookingAtTarget(target, 2.0, Eigen::Vector3d::Zero());
  for (int k = 0; k < 20; ++k) {
    const TargetPose pose = noisyPose(target, camera, truth, 0.5, rng);
    if (pose.refusal != TargetPoseRefusal::kNonlinear) continue;
    ++fold;
    EXPECT_NE(pose.reason.find("not determined to first order"), std::string::npos) << pose.reason;
  }
  EXPECT_GE(fold, 16);
}

TEST(TargetPoseTest, RejectsBadInput) {
  const CalibrationTarget target = test::testAprilGrid(2, 2);
  const PinholeCamera camera = test::targetTestCameras()[0];
  const Eigen::Vector2d px(100.0, 100.0);
  const std::vector<CornerObservation> four{{0, px}, {1, px}, {2, px}, {3, px}};
  test::expectInvalidArgumentNaming([&] { estimateTargetPose({{0, px}, {1, px}, {1, px}, {3, px}}, target, camera); },
                                    "corner 1 is listed twice");
  test::expectInvalidArgumentNaming(
      [&] { estimateTargetPose({{0, px}, {1, px}, {2, Eigen::Vector2d(1.0, std::nan(""))}, {3, px}}, target, camera); },
      "corner 2 has a non-finite pixel");
  TargetPoseOptions options;
  options.pixel_sigma_px = 0.0;
  test::expectInvalidArgumentNaming([&] { estimateTargetPose(four, target, camera, options); }, "pixel_sigma_px");
  EXPECT_THROW(estimateTargetPose({{0, px}, {1, px}, {2, px}, {target.cornerCount(), px}}, target, camera), OutOfRange);
}

}  // namespace
}  // namespace obscal
