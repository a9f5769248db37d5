// Camera measurement model (docs/derivations.md (D27)-(D29)): the landmark in the camera frame against
// an independent composition, the body-pose Jacobian as the source writes it (D27), and every
// Jacobian of the 3-D point, the normalised and the pixel projection against central differences
// through the project's perturbations.
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "numerical_jacobian.h"
#include "obscal/core/errors.h"
#include "obscal/core/skew.h"
#include "obscal/models/camera_projection.h"
#include "obscal/models/landmark_in_camera.h"
#include "random_elements.h"

namespace obscal {
namespace {

using test::centralDifferenceJacobian;

struct Case {
  std::string name;
  SE3 T_ab;
  SE3 T_bc;
  BodyTwist twist;
  double dt_s;
  Eigen::Vector3d l_a;
};

// The body pose after the first-order shift, built independently of the library's helper.
SE3 shifted(const SE3& T_ab, const BodyTwist& twist, double dt_s) {
  return SE3(T_ab.rotation() * SO3::Exp(twist.omega_ba_b * dt_s),
             T_ab.translation() + T_ab.rotation().matrix() * twist.v_ba_b * dt_s);
}

// A case whose landmark lies at p_c in the camera frame.
Case withPointInCamera(std::string name, const SE3& T_ab, const SE3& T_bc, const BodyTwist& twist, double dt_s,
                       const Eigen::Vector3d& p_c) {
  return {std::move(name), T_ab, T_bc, twist, dt_s, (shifted(T_ab, twist, dt_s) * T_bc).act(p_c)};
}

std::vector<Case> cases() {
  std::mt19937 rng(211);
  const auto randomPose = [&](double angle) { return SE3::Exp(test::tangentWithAngle<SE3>(rng, angle)); };
  const auto randomTwist = [&] { return BodyTwist{test::randomVector(rng, 3, 1.5), test::randomVector(rng, 3, 2.0)}; };
  std::vector<Case> out;
  out.push_back(withPointInCamera("identity", SE3(), SE3(), BodyTwist{}, 0.0, Eigen::Vector3d(0.2, -0.1, 2.0)));
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d p_c(test::randomVector(rng, 1, 0.8)(0), test::randomVector(rng, 1, 0.6)(0),
                              1.0 + 4.0 * std::abs(test::randomVector(rng, 1, 1.0)(0)));
    out.push_back(withPointInCamera("random", randomPose(1.3), randomPose(0.8), randomTwist(),
                                    test::randomVector(rng, 1, 0.05)(0), p_c));
  }
  out.push_back(withPointInCamera("near pi", randomPose(M_PI - 1e-6), randomPose(M_PI - 1e-6), randomTwist(), 0.02,
                                  Eigen::Vector3d(0.3, 0.2, 3.0)));
  out.push_back(withPointInCamera("near optical axis", randomPose(1.0), randomPose(0.5), randomTwist(), -0.03,
                                  Eigen::Vector3d(1e-7, -2e-7, 2.5)));
  out.push_back(withPointInCamera("far off axis", randomPose(2.0), randomPose(0.5), randomTwist(), 0.01,
                                  Eigen::Vector3d(1.5, -1.1, 1.0)));
  out.push_back(withPointInCamera("landmark close to camera", randomPose(0.7), randomPose(0.3), randomTwist(), 0.01,
                                  Eigen::Vector3d(0.02, -0.01, 0.05)));
  return out;
}

TEST(CameraTest, LandmarkInCameraIsTheInverseCompositionApplied) {
  for (const Case& c : cases()) {
    const Eigen::Vector3d expected = (shifted(c.T_ab, c.twist, c.dt_s) * c.T_bc).inverse().act(c.l_a);
    EXPECT_LT((landmarkInCamera(c.T_ab, c.twist, c.dt_s, c.T_bc, c.l_a) - expected).norm(), 1e-12) << c.name;
  }
}

TEST(CameraTest, SeedEq22MatchesCentralDifferences) {
  // D27 reduced to the source's case exactly: no extrinsic, no time offset,
  // Dp/D(phi, r, l) = [C^T l^x, -C^T, C^T].
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    const Eigen::Matrix3d C_T = c.T_ab.rotation().matrix().transpose();
    Eigen::Matrix<double, 3, 9> seed_eq22;
    seed_eq22 << C_T * skew(c.l_a), -C_T, C_T;
    const auto p = [&](const SE3& T, const Eigen::Vector3d& l) { return landmarkInCamera(T, BodyTwist{}, 0.0, SE3(), l); };
    Eigen::Matrix<double, 3, 9> numeric;
    numeric << centralDifferenceJacobian([&](const SE3& T) { return p(T, c.l_a); }, c.T_ab),
        centralDifferenceJacobian([&](const Eigen::Vector3d& l) { return p(c.T_ab, l); }, c.l_a);
    EXPECT_JACOBIAN_NEAR(seed_eq22, numeric, 1e-6);
  }
}

TEST(CameraTest, SeedEq22WithLMinusRWouldBeWrongUnderTheSplitPerturbation) {
  // The tempting C^T (l - r)^x (the Jacobian for an additive position perturbation) is not the
  // Jacobian of the project's split perturbation whenever r != 0: it misses C^T r^x.
  const SE3 T_ab(SO3::Exp(Eigen::Vector3d(0.3, -0.2, 0.5)), Eigen::Vector3d(2.0, -1.0, 0.5));
  const Eigen::Vector3d l_a(4.0, 1.0, 3.0);
  const Eigen::Matrix3d C_T = T_ab.rotation().matrix().transpose();
  const Eigen::MatrixXd numeric = centralDifferenceJacobian([&](const SE3& T) {
    return landmarkInCamera(T, BodyTwist{}, 0.0, SE3(), l_a);
  }, T_ab);
  const Eigen::Matrix3d with_l_minus_r = C_T * skew(l_a - T_ab.translation());
  EXPECT_GT((numeric.leftCols<3>() - with_l_minus_r).cwiseAbs().maxCoeff(), 0.5);
  EXPECT_LT((numeric.leftCols<3>() - C_T * skew(l_a)).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(CameraTest, LandmarkJacobiansMatchCentralDifferences) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    LandmarkInCameraJacobians J;
    landmarkInCamera(c.T_ab, c.twist, c.dt_s, c.T_bc, c.l_a, &J);
    EXPECT_JACOBIAN_NEAR(J.J_p_T_ab, centralDifferenceJacobian([&](const SE3& T) {
      return landmarkInCamera(T, c.twist, c.dt_s, c.T_bc, c.l_a);
    }, c.T_ab), 1e-6);
    EXPECT_JACOBIAN_NEAR(J.J_p_l_a, centralDifferenceJacobian([&](const Eigen::Vector3d& l) {
      return landmarkInCamera(c.T_ab, c.twist, c.dt_s, c.T_bc, l);
    }, c.l_a), 1e-6);
    EXPECT_JACOBIAN_NEAR(J.J_p_T_bc, centralDifferenceJacobian([&](const SE3& T) {
      return landmarkInCamera(c.T_ab, c.twist, c.dt_s, T, c.l_a);
    }, c.T_bc), 1e-6);
    EXPECT_JACOBIAN_NEAR(J.J_p_dt, centralDifferenceJacobian([&](double dt) {
      return landmarkInCamera(c.T_ab, c.twist, dt, c.T_bc, c.l_a);
    }, c.dt_s), 1e-6);
  }
}

// Checks every block of J against central differences of y(...).value() through the perturbations.
template <typename Y>
void expectCameraJacobiansMatch(const Case& c, const CameraJacobians& J, Y&& y, double tolerance) {
  EXPECT_JACOBIAN_NEAR(J.J_y_T_ab, centralDifferenceJacobian([&](const SE3& T) {
    return y(T, c.dt_s, c.T_bc, c.l_a).value();
  }, c.T_ab), tolerance);
  EXPECT_JACOBIAN_NEAR(J.J_y_l_a, centralDifferenceJacobian([&](const Eigen::Vector3d& l) {
    return y(c.T_ab, c.dt_s, c.T_bc, l).value();
  }, c.l_a), tolerance);
  EXPECT_JACOBIAN_NEAR(J.J_y_T_bc, centralDifferenceJacobian([&](const SE3& T) {
    return y(c.T_ab, c.dt_s, T, c.l_a).value();
  }, c.T_bc), tolerance);
  EXPECT_JACOBIAN_NEAR(J.J_y_dt, centralDifferenceJacobian([&](double dt) {
    return y(c.T_ab, dt, c.T_bc, c.l_a).value();
  }, c.dt_s), tolerance);
}

TEST(CameraTest, NormalizedJacobiansMatchCentralDifferences) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    CameraJacobians J;
    ASSERT_TRUE(predictNormalizedProjection(c.T_ab, c.twist, c.dt_s, c.T_bc, c.l_a, &J).has_value());
    expectCameraJacobiansMatch(c, J, [&](const SE3& T_ab, double dt, const SE3& T_bc, const Eigen::Vector3d& l) {
      return predictNormalizedProjection(T_ab, c.twist, dt, T_bc, l);
    }, 1e-6);
  }
}

TEST(CameraTest, PixelJacobiansMatchCentralDifferences) {
  const std::vector<double> intrinsics{458.654, 457.296, 367.215, 248.375};
  const std::vector<PinholeCamera> cameras{
      PinholeCamera(DistortionModel::kNone, intrinsics, {}),
      PinholeCamera(DistortionModel::kRadTan, intrinsics, {-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05}),
      PinholeCamera(DistortionModel::kEquidistant, {190.978, 190.973, 254.932, 256.897},
                    {0.0034824, 0.00071503, -0.0020532, 0.00020294})};
  for (const PinholeCamera& camera : cameras) {
    for (const Case& c : cases()) {
      SCOPED_TRACE(std::string(kalibrName(camera.model())) + ", " + c.name);
      CameraJacobians J;
      ASSERT_TRUE(predictPixel(camera, c.T_ab, c.twist, c.dt_s, c.T_bc, c.l_a, &J).has_value());
      expectCameraJacobiansMatch(c, J, [&](const SE3& T_ab, double dt, const SE3& T_bc, const Eigen::Vector3d& l) {
        return predictPixel(camera, T_ab, c.twist, dt, T_bc, l);
      }, 1e-6);
    }
  }
}

TEST(CameraTest, ReportsLandmarksBehindTheCamera) {
  const PinholeCamera camera(DistortionModel::kRadTan, {458.654, 457.296, 367.215, 248.375},
                             {-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05});
  for (const Eigen::Vector3d& p_c : {Eigen::Vector3d(0.1, 0.2, -2.0), Eigen::Vector3d(0.5, 0.2, 0.0)}) {
    const Case c = withPointInCamera("behind", SE3::Exp((SE3::Tangent() << 0.1, 0.2, 0.3, 1, 2, 3).finished()),
                                     SE3(SO3::Exp(Eigen::Vector3d(0.0, 0.4, 0.0)), Eigen::Vector3d(0.1, 0, 0)),
                                     BodyTwist{Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 0)}, 0.01, p_c);
    CameraJacobians J;
    J.J_y_dt.setConstant(7.0);
    EXPECT_FALSE(predictPixel(camera, c.T_ab, c.twist, c.dt_s, c.T_bc, c.l_a, &J).has_value()) << p_c.transpose();
    EXPECT_FALSE(predictNormalizedProjection(c.T_ab, c.twist, c.dt_s, c.T_bc, c.l_a, &J).has_value());
    EXPECT_TRUE((J.J_y_dt.array() == 7.0).all()) << "the Jacobians must be left untouched";
  }
}

TEST(CameraTest, ImageNoiseCovarianceIsIsotropicAndValidated) {
  EXPECT_EQ(imageNoiseCovariance(0.5), (Eigen::Matrix2d() << 0.25, 0.0, 0.0, 0.25).finished());
  EXPECT_THROW(imageNoiseCovariance(0.0), InvalidArgument);
  EXPECT_THROW(imageNoiseCovariance(-1.0), InvalidArgument);
  EXPECT_THROW(imageNoiseCovariance(std::nan("")), InvalidArgument);
  EXPECT_THROW(imageNoiseCovariance(INFINITY), InvalidArgument);
}

}  // namespace
}  // namespace obscal
