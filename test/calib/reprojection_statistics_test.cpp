// Reprojection statistics: hand-computed values, the expected fractions on noise drawn as modelled
// (through the reprojection cost's pixel errors), and the input checks.
#include "obscal/calib/reprojection_statistics.h"

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cost_function_jacobians.h"
#include "expect_invalid_argument.h"
#include "obscal/calib/target_corners_cost.h"
#include "target_views.h"

namespace obscal {
namespace {

TEST(ReprojectionStatisticsTest, HandComputedValues) {
  ImageReprojection first{{Eigen::Vector2d(3.0, 4.0), Eigen::Vector2d(0.0, 0.0), std::nullopt},
                          Eigen::Matrix2d::Identity()};
  ImageReprojection second{{Eigen::Vector2d(1.0, -1.0)}, 4.0 * Eigen::Matrix2d::Identity()};
  const ReprojectionStatistics s = reprojectionStatistics({first, second});
  EXPECT_EQ(s.images, 2);
  EXPECT_EQ(s.corners, 3);
  EXPECT_EQ(s.unprojected, 1);
  EXPECT_DOUBLE_EQ(s.rms_u_px, std::sqrt(10.0 / 3.0));
  EXPECT_DOUBLE_EQ(s.rms_v_px, std::sqrt(17.0 / 3.0));
  EXPECT_DOUBLE_EQ(s.rms_px, 3.0);
  EXPECT_DOUBLE_EQ(s.max_px, 5.0);
  // e^T R^-1 e: 25, 0, 2 / 4.
  EXPECT_DOUBLE_EQ(s.whitened_rms, std::sqrt(25.5 / 6.0));
  EXPECT_DOUBLE_EQ(s.fraction_above_3_sigma, 1.0 / 3.0);
  const std::string line = describe(s);
  EXPECT_NE(line.find("3 corners in 2 images (1 not projected): RMS 3.00 px"), std::string::npos) << line;
  EXPECT_NE(line.find("33.3 % above 3 sigma"), std::string::npos) << line;
}

TEST(ReprojectionStatisticsTest, EmptyInputGivesZeros) {
  const ReprojectionStatistics s = reprojectionStatistics({ImageReprojection{{std::nullopt}, Eigen::Matrix2d::Identity()}});
  EXPECT_EQ(s.corners, 0);
  EXPECT_EQ(s.unprojected, 1);
  EXPECT_EQ(s.rms_px, 0.0);
  EXPECT_EQ(s.fraction_above_3_sigma, 0.0);
}

// Pixels drawn with a correlated covariance R, errors from the reprojection cost at the true state:
// whitened RMS 1, per-axis RMS sqrt(R_uu), sqrt(R_vv), exp(-4.5) = 1.11 % above 3 sigma. 500 images of
// 24 corners: the fraction's standard deviation is sqrt(p (1 - p) / 12000) = 0.001, the whitened
// RMS's 1 / sqrt(4 * 12000) = 0.005; the bands are 4 of them.
TEST(ReprojectionStatisticsTest, NoiseAsModelledGivesTheExpectedFractions) {
  const CalibrationTarget target = test::testAprilGrid(3, 2);
  const PinholeCamera camera = test::targetTestCameras()[1];
  const SE3 T_tc = test::cameraLookingAtTarget(target, 0.9, Eigen::Vector3d(0.3, -0.2, 0.1));
  Eigen::Matrix2d R;
  R << 0.36, 0.12, 0.12, 0.81;
  // The keyframe is the camera at the image's time: T_ab = T_tc, T_bc = I, at rest, no offset.
  const auto T_ab = test::parametersOf(T_tc), T_bc = test::parametersOf(SE3());
  const Eigen::Vector3d v = Eigen::Vector3d::Zero();
  const double tau = 0.0;
  const std::vector<const double*> blocks = {T_ab.data(), v.data(), T_bc.data(), &tau};
  std::mt19937 rng(1415);
  std::vector<ImageReprojection> images;
  for (int k = 0; k < 500; ++k) {
    const TargetCornersAtVelocityCost cost(camera, target, test::observeTarget(camera, target, T_tc, R, rng), R,
                                           Eigen::Vector3d::Zero(), 0, 0);
    images.push_back({cost.pixelErrors(blocks.data()), R});
  }
  const ReprojectionStatistics s = reprojectionStatistics(images);
  ASSERT_EQ(s.corners, 500 * target.cornerCount());
  EXPECT_NEAR(s.whitened_rms, 1.0, 0.02);
  EXPECT_NEAR(s.fraction_above_3_sigma, std::exp(-4.5), 0.004);
  EXPECT_NEAR(s.rms_u_px, 0.6, 0.02);
  EXPECT_NEAR(s.rms_v_px, 0.9, 0.03);
}

TEST(ReprojectionStatisticsTest, RejectsBadInput) {
  test::expectInvalidArgumentNaming(
      [] { reprojectionStatistics({ImageReprojection{{Eigen::Vector2d(1.0, 1.0)}, -Eigen::Matrix2d::Identity()}}); },
      "pixel covariance");
  test::expectInvalidArgumentNaming(
      [] {
        reprojectionStatistics(
            {ImageReprojection{{Eigen::Vector2d(std::nan(""), 1.0)}, Eigen::Matrix2d::Identity()}});
      },
      "not finite");
}

}  // namespace
}  // namespace obscal
