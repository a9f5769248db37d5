// Pinhole camera intrinsics and distortion: projections against the closed forms of the models
// OpenCV documents and against OpenCV's own projectPoints (pixel and Jacobian), d(pixel)/d(point)
// against central differences, the behind-camera contract and the validation of Kalibr-style
// intrinsics.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include "expect_invalid_argument.h"
#include "numerical_jacobian.h"
#include "obscal/models/pinhole_camera.h"

namespace obscal {
namespace {

using test::centralDifferenceJacobian;
using test::expectInvalidArgumentNaming;

// cam0 of /work/shared/data/kalibr_configs/euroc_kalibr_imucam_chain.yaml.
const std::vector<double> kEurocIntrinsics{458.654, 457.296, 367.215, 248.375};
const std::vector<double> kEurocRadTan{-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05};
// A TUM-VI-like fisheye (equidistant) calibration.
const std::vector<double> kFisheyeIntrinsics{190.978, 190.973, 254.932, 256.897};
const std::vector<double> kFisheyeCoeffs{0.0034824, 0.00071503, -0.0020532, 0.00020294};

std::vector<PinholeCamera> cameras() {
  return {PinholeCamera(DistortionModel::kNone, kEurocIntrinsics, {}),
          PinholeCamera(DistortionModel::kRadTan, kEurocIntrinsics, kEurocRadTan),
          PinholeCamera(DistortionModel::kRadTan, kEurocIntrinsics, {-0.28, 0.074, 2e-4, -1e-4, 0.01}),
          PinholeCamera(DistortionModel::kEquidistant, kFisheyeIntrinsics, kFisheyeCoeffs)};
}

// On, near and far off the optical axis, close to and far from the camera.
std::vector<Eigen::Vector3d> points() {
  return {Eigen::Vector3d(0.0, 0.0, 2.0),    Eigen::Vector3d(1e-7, -2e-7, 1.5), Eigen::Vector3d(0.3, -0.2, 1.0),
          Eigen::Vector3d(1.6, -1.2, 1.0),   Eigen::Vector3d(-0.01, 0.02, 0.05), Eigen::Vector3d(-40, 25, 100)};
}

// The radtan and equidistant models as OpenCV documents them (calib3d and fisheye module pages),
// written out independently of OpenCV's implementation.
Eigen::Vector2d referenceProjection(const PinholeCamera& camera, const Eigen::Vector3d& p) {
  const Eigen::Vector4d& f = camera.intrinsics();
  const Eigen::VectorXd& k = camera.distortionCoeffs();
  const double x = p.x() / p.z(), y = p.y() / p.z();
  const double r2 = x * x + y * y;
  double xd = x, yd = y;
  if (camera.model() == DistortionModel::kRadTan) {
    const double k3 = k.size() == 5 ? k(4) : 0.0;
    const double radial = 1.0 + k(0) * r2 + k(1) * r2 * r2 + k3 * r2 * r2 * r2;
    xd = x * radial + 2.0 * k(2) * x * y + k(3) * (r2 + 2.0 * x * x);
    yd = y * radial + k(2) * (r2 + 2.0 * y * y) + 2.0 * k(3) * x * y;
  } else if (camera.model() == DistortionModel::kEquidistant) {
    const double r = std::sqrt(r2);
    const double theta = std::atan(r);
    const double t2 = theta * theta;
    const double theta_d = theta * (1.0 + k(0) * t2 + k(1) * t2 * t2 + k(2) * t2 * t2 * t2 + k(3) * t2 * t2 * t2 * t2);
    const double scale = r > 0.0 ? theta_d / r : 1.0;
    xd = x * scale;
    yd = y * scale;
  }
  return Eigen::Vector2d(f(0) * xd + f(2), f(1) * yd + f(3));
}

TEST(PinholeCameraTest, WithoutDistortionIsFocalLengthTimesRatioPlusPrincipalPoint) {
  const PinholeCamera none(DistortionModel::kNone, kEurocIntrinsics, {});
  // Through OpenCV: radtan with zero coefficients is the undistorted pinhole.
  const PinholeCamera zero_radtan(DistortionModel::kRadTan, kEurocIntrinsics, {0.0, 0.0, 0.0, 0.0});
  for (const Eigen::Vector3d& p : points()) {
    const Eigen::Vector2d expected(458.654 * p.x() / p.z() + 367.215, 457.296 * p.y() / p.z() + 248.375);
    EXPECT_LT((none.project(p).value() - expected).norm(), 1e-9) << p.transpose();
    EXPECT_LT((zero_radtan.project(p).value() - expected).norm(), 1e-9) << p.transpose();
  }
}

TEST(PinholeCameraTest, DistortedProjectionMatchesIndependentFormulas) {
  for (const PinholeCamera& camera : cameras()) {
    for (const Eigen::Vector3d& p : points()) {
      EXPECT_LT((camera.project(p).value() - referenceProjection(camera, p)).norm(), 1e-9)
          << kalibrName(camera.model()) << " at " << p.transpose();
    }
  }
}

// OpenCV's projection of p_c with rvec = tvec = 0, and d(pixel)/d(tvec) = d(pixel)/d(p_c) from its
// Jacobian (columns: projectPoints (rvec, tvec, f, c, dist); fisheye (f, c, k, rvec, tvec, alpha)).
Eigen::Vector2d openCvProjection(const PinholeCamera& camera, const Eigen::Vector3d& p,
                                 Eigen::Matrix<double, 2, 3>* J_pixel_p) {
  const Eigen::Vector4d& f = camera.intrinsics();
  const cv::Matx33d K(f(0), 0.0, f(2), 0.0, f(1), f(3), 0.0, 0.0, 1.0);
  std::vector<double> coeffs(camera.distortionCoeffs().data(),
                             camera.distortionCoeffs().data() + camera.distortionCoeffs().size());
  const std::vector<cv::Point3d> object{{p.x(), p.y(), p.z()}};
  const cv::Vec3d zero(0.0, 0.0, 0.0);
  std::vector<cv::Point2d> image;
  cv::Mat jacobian;
  int tvec_column = 3;
  if (camera.model() == DistortionModel::kEquidistant) {
    cv::fisheye::projectPoints(object, image, zero, zero, K, coeffs, 0.0, jacobian);
    tvec_column = 11;
  } else {
    cv::projectPoints(object, zero, zero, K, coeffs, image, jacobian);
  }
  for (int row = 0; row < 2; ++row) {
    for (int col = 0; col < 3; ++col) (*J_pixel_p)(row, col) = jacobian.at<double>(row, tvec_column + col);
  }
  return Eigen::Vector2d(image[0].x, image[0].y);
}

TEST(PinholeCameraTest, DistortedProjectionAndJacobianMatchOpenCv) {
  for (const PinholeCamera& camera : cameras()) {
    if (camera.model() == DistortionModel::kNone) continue;
    for (const Eigen::Vector3d& p : points()) {
      SCOPED_TRACE(std::string(kalibrName(camera.model())) + " at " + std::to_string(p.x()) + " " +
                   std::to_string(p.y()) + " " + std::to_string(p.z()));
      Eigen::Matrix<double, 2, 3> J, J_opencv;
      const Eigen::Vector2d pixel = camera.project(p, &J).value();
      EXPECT_LT((pixel - openCvProjection(camera, p, &J_opencv)).norm(), 1e-9);
      EXPECT_JACOBIAN_NEAR(J, J_opencv, 1e-9);
    }
  }
}

TEST(PinholeCameraTest, NormalizedProjectionIsTheRatioWithSeedEq6Jacobian) {
  for (const Eigen::Vector3d& p : points()) {
    Eigen::Matrix<double, 2, 3> J;
    const Eigen::Vector2d s = projectNormalized(p, &J).value();
    EXPECT_LT((s - Eigen::Vector2d(p.x() / p.z(), p.y() / p.z())).norm(), 1e-15);
    EXPECT_JACOBIAN_NEAR(J, centralDifferenceJacobian([](const Eigen::Vector3d& q) {
      return projectNormalized(q).value();
    }, p), 1e-6);
  }
}

TEST(PinholeCameraTest, PixelJacobianMatchesCentralDifferences) {
  for (const PinholeCamera& camera : cameras()) {
    for (const Eigen::Vector3d& p : points()) {
      SCOPED_TRACE(std::string(kalibrName(camera.model())) + " at " + std::to_string(p.x()) + " " +
                   std::to_string(p.y()) + " " + std::to_string(p.z()));
      Eigen::Matrix<double, 2, 3> J;
      camera.project(p, &J);
      EXPECT_JACOBIAN_NEAR(J, centralDifferenceJacobian([&](const Eigen::Vector3d& q) {
        return camera.project(q).value();
      }, p), 1e-6);
    }
  }
}

TEST(PinholeCameraTest, ReportsPointsThatCannotBeProjected) {
  const std::vector<Eigen::Vector3d> unprojectable{
      Eigen::Vector3d(0.1, 0.2, -1.0), Eigen::Vector3d(0.1, 0.2, 0.0),
      Eigen::Vector3d(0.1, 0.2, 0.5 * PinholeCamera::kMinDepth), Eigen::Vector3d(0.1, 0.2, std::nan(""))};
  for (const PinholeCamera& camera : cameras()) {
    for (const Eigen::Vector3d& p : unprojectable) {
      Eigen::Matrix<double, 2, 3> J = Eigen::Matrix<double, 2, 3>::Constant(7.0);
      EXPECT_FALSE(camera.project(p, &J).has_value()) << kalibrName(camera.model()) << " at " << p.transpose();
      EXPECT_TRUE((J.array() == 7.0).all()) << "the Jacobian must be left untouched";
      EXPECT_FALSE(projectNormalized(p, &J).has_value());
      EXPECT_TRUE((J.array() == 7.0).all());
    }
    EXPECT_TRUE(camera.project(Eigen::Vector3d(0.1, 0.2, 2.0 * PinholeCamera::kMinDepth)).has_value());
  }
}


TEST(PinholeCameraTest, RejectsInvalidIntrinsicsNamingTheField) {
  using DM = DistortionModel;
  const std::vector<double> no_coeffs;
  expectInvalidArgumentNaming([&] { PinholeCamera(DM::kNone, {0.0, 450, 320, 240}, no_coeffs); }, "intrinsics");
  expectInvalidArgumentNaming([&] { PinholeCamera(DM::kNone, {450, -1.0, 320, 240}, no_coeffs); }, "intrinsics");
  expectInvalidArgumentNaming([&] { PinholeCamera(DM::kNone, {450, 450, std::nan(""), 240}, no_coeffs); }, "intrinsics");
  expectInvalidArgumentNaming([&] { PinholeCamera(DM::kNone, {450, INFINITY, 320, 240}, no_coeffs); }, "intrinsics");
  expectInvalidArgumentNaming([&] { PinholeCamera(DM::kNone, {450, 450, 320}, no_coeffs); }, "intrinsics");
  expectInvalidArgumentNaming([&] { PinholeCamera(DM::kRadTan, kEurocIntrinsics, {0.1, 0.2, 0.0}); }, "distortion_coeffs");
  expectInvalidArgumentNaming([&] { PinholeCamera(DM::kRadTan, kEurocIntrinsics, {0, 0, 0, 0, 0, 0}); }, "distortion_coeffs");
  expectInvalidArgumentNaming([&] { PinholeCamera(DM::kEquidistant, kFisheyeIntrinsics, {0, 0, 0, 0, 0}); },
                      "distortion_coeffs");
  expectInvalidArgumentNaming([&] { PinholeCamera(DM::kNone, kEurocIntrinsics, {0.1}); }, "distortion_coeffs");
  expectInvalidArgumentNaming([&] { PinholeCamera(DM::kRadTan, kEurocIntrinsics, {0.1, std::nan(""), 0, 0}); },
                      "distortion_coeffs");
  expectInvalidArgumentNaming([&] { PinholeCamera::fromKalibr("fov", kEurocIntrinsics, {0.9}); }, "distortion_model");
}

TEST(PinholeCameraTest, ReadsKalibrNames) {
  const PinholeCamera radtan = PinholeCamera::fromKalibr("radtan", kEurocIntrinsics, kEurocRadTan);
  EXPECT_EQ(radtan.model(), DistortionModel::kRadTan);
  EXPECT_EQ(radtan.intrinsics(), Eigen::Vector4d(458.654, 457.296, 367.215, 248.375));
  EXPECT_EQ(radtan.distortionCoeffs().size(), 4);
  EXPECT_EQ(PinholeCamera::fromKalibr("equidistant", kFisheyeIntrinsics, kFisheyeCoeffs).model(),
            DistortionModel::kEquidistant);
  for (DistortionModel m : {DistortionModel::kNone, DistortionModel::kRadTan, DistortionModel::kEquidistant}) {
    EXPECT_EQ(parseDistortionModel(kalibrName(m)), m);
  }
}

}  // namespace
}  // namespace obscal
