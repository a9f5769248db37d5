// The reprojection factor of a target image on an IMU keyframe (docs/derivations.md (D110)): its
// prediction against an independent composition, every Jacobian against central differences, the
// corners that cannot be projected, the whitening over Monte Carlo draws, and its input checks.
#include "obscal/calib/target_corners_cost.h"

#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cost_function_jacobians.h"
#include "expect_invalid_argument.h"
#include "obscal/core/errors.h"
#include "obscal/models/camera_projection.h"
#include "random_elements.h"
#include "target_views.h"

namespace obscal {
namespace {

using test::ceresTangentJacobian;
using test::numericPoseJacobian;
using test::parametersOf;
using test::residualWith;

constexpr Timestamp kImageStampNs = 3'000'000'000;

// One image on one keyframe: the keyframe state (T_ab at t_k, v_ba_a, omega), the extrinsic, the
// offset, and the camera pose T_tc at the image's body time that they imply.
struct Scene {
  std::string name;
  SE3 T_ab;
  Eigen::Vector3d v_ba_a;
  Eigen::Vector3d omega_ba_b;
  SE3 T_bc;
  double tau_bc;
  Timestamp t_k_ns;
  SE3 T_tc;  // the camera at t_c + tau_bc
};

double shiftOf(const Scene& s) { return toSeconds(kImageStampNs - s.t_k_ns) + s.tau_bc; }

// The keyframe state that puts the camera at T_tc at the image's body time: the shift D110 inverted,
// C_ab = C_s Exp(-omega dt), r_ba_a = r_s - v_ba_a dt with T_s = T_tc T_bc^-1.
Scene sceneWithCameraAt(std::string name, const SE3& T_tc, const SE3& T_bc, const Eigen::Vector3d& v_ba_a,
                        const Eigen::Vector3d& omega_ba_b, double tau_bc, Timestamp t_k_ns) {
  Scene s{std::move(name), SE3(), v_ba_a, omega_ba_b, T_bc, tau_bc, t_k_ns, T_tc};
  const double dt = shiftOf(s);
  const SE3 T_s = T_tc * T_bc.inverse();
  s.T_ab = SE3(T_s.rotation() * SO3::Exp(-omega_ba_b * dt), T_s.translation() - v_ba_a * dt);
  return s;
}

std::vector<Scene> scenes(const CalibrationTarget& target) {
  std::mt19937 rng(1410);
  const auto randomPose = [&](double angle) { return SE3::Exp(test::tangentWithAngle<SE3>(rng, angle)); };
  std::vector<Scene> out;
  out.push_back(sceneWithCameraAt("frontal, at rest, no offset", test::cameraLookingAtTarget(target, 0.8, {0, 0, 0}),
                                  SE3(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.0, kImageStampNs));
  out.push_back(sceneWithCameraAt("oblique, moving", test::cameraLookingAtTarget(target, 1.2, {0.5, -0.4, 0.3}),
                                  randomPose(0.8), Eigen::Vector3d(0.6, -0.3, 0.4), Eigen::Vector3d(0.8, -1.1, 0.5),
                                  0.012, kImageStampNs - 4'000'000));
  out.push_back(sceneWithCameraAt("close, fast, keyframe after the image",
                                  test::cameraLookingAtTarget(target, 0.35, {-0.3, 0.2, 2.0}), randomPose(1.5),
                                  Eigen::Vector3d(-1.5, 0.8, 1.1), Eigen::Vector3d(-2.0, 1.5, 3.0), -0.03,
                                  kImageStampNs + 9'000'000));
  out.push_back(sceneWithCameraAt("extrinsic near pi", test::cameraLookingAtTarget(target, 1.0, {0.2, 0.6, -0.1}),
                                  randomPose(M_PI - 1e-6), Eigen::Vector3d(0.2, 0.1, -0.9),
                                  Eigen::Vector3d(0.3, 0.2, -0.4), 0.004, kImageStampNs - 1'000'000));
  return out;
}

// The blocks (T_ab, v_ba_a, T_bc, tau_bc) of a scene, kept alive with their pointers.
struct Blocks {
  explicit Blocks(const Scene& s)
      : T_ab(parametersOf(s.T_ab)), v_ba_a(s.v_ba_a), T_bc(parametersOf(s.T_bc)), tau_bc(s.tau_bc),
        pointers{T_ab.data(), v_ba_a.data(), T_bc.data(), &tau_bc} {}
  std::array<double, 7> T_ab;
  Eigen::Vector3d v_ba_a;
  std::array<double, 7> T_bc;
  double tau_bc;
  std::vector<const double*> pointers;
};

Eigen::Matrix2d correlatedPixelCovariance() {
  Eigen::Matrix2d R;
  R << 0.36, 0.12, 0.12, 0.81;  // sigma_u 0.6 px, sigma_v 0.9 px, correlation 0.22
  return R;
}

TargetCornersAtVelocityCost costOf(const PinholeCamera& camera, const CalibrationTarget& target, const Scene& s,
                                   const std::vector<CornerObservation>& corners, const Eigen::Matrix2d& R) {
  return TargetCornersAtVelocityCost(camera, target, corners, R, s.omega_ba_b, kImageStampNs, s.t_k_ns);
}

// The cost of the exact pixels of a scene, with a 1 px sigma (whitening the identity).
TargetCornersAtVelocityCost exactCost(const PinholeCamera& camera, const CalibrationTarget& target, const Scene& s) {
  return costOf(camera, target, s, test::observeTarget(camera, target, s.T_tc), imageNoiseCovariance(1.0));
}

// At the state that produced the pixels, every residual vanishes: the prediction is the corner seen
// from the independently composed camera pose T_tc (the shifted keyframe pose times T_bc).
TEST(TargetCornersCostTest, PredictsThePixelsOfTheComposedCameraPose) {
  const CalibrationTarget target = test::testAprilGrid(3, 2);
  for (const PinholeCamera& camera : test::targetTestCameras()) {
    for (const Scene& s : scenes(target)) {
      SCOPED_TRACE(s.name);
      const std::vector<CornerObservation> exact =
          test::observeTarget(camera, target, s.T_tc);
      ASSERT_EQ(static_cast<int>(exact.size()), target.cornerCount());
      const TargetCornersAtVelocityCost cost = costOf(camera, target, s, exact, imageNoiseCovariance(0.5));
      const Blocks x(s);
      const Eigen::VectorXd r = residualWith(cost, x.pointers, 0, x.T_ab.data());
      EXPECT_EQ(r.size(), 2 * target.cornerCount());
      EXPECT_LT(r.cwiseAbs().maxCoeff(), 1e-7);
    }
  }
}

// A wrong sign of the shift or of the offset moves the prediction: the residual at the true state is
// zero only with dt = (t_c - t_k) + tau_bc.
TEST(TargetCornersCostTest, ShiftsByTheOffsetInTheConventionsSense) {
  const CalibrationTarget target = test::testAprilGrid(3, 2);
  const PinholeCamera camera = test::targetTestCameras()[1];
  const Scene s = scenes(target)[1];
  const TargetCornersAtVelocityCost cost = exactCost(camera, target, s);
  Blocks x(s);
  x.tau_bc = -s.tau_bc;
  // 24 ms of motion at ~1 m/s and ~1.5 rad/s is many pixels.
  EXPECT_GT(residualWith(cost, x.pointers, 3, &x.tau_bc).cwiseAbs().maxCoeff(), 5.0);
}

TEST(TargetCornersCostTest, JacobiansMatchCentralDifferences) {
  const CalibrationTarget target = test::testAprilGrid(3, 2);
  std::mt19937 rng(9);
  for (const PinholeCamera& camera : test::targetTestCameras()) {
    for (const Scene& s : scenes(target)) {
      SCOPED_TRACE(std::string(kalibrName(camera.model())) + ", " + s.name);
      // Pixels off the prediction, so that the Jacobians are taken away from a zero residual.
      const auto noisy = test::observeTarget(camera, target, s.T_tc, 4.0 * Eigen::Matrix2d::Identity(), rng);
      const TargetCornersAtVelocityCost cost = costOf(camera, target, s, noisy, correlatedPixelCovariance());
      const Blocks x(s);
      const std::vector<const double*>& b = x.pointers;
      EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(cost, b, 0, true), numericPoseJacobian(cost, b, 0), 1e-6);
      EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(cost, b, 1, false), test::numericEuclideanJacobian<3>(cost, b, 1),
                           1e-6);
      EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(cost, b, 2, true), numericPoseJacobian(cost, b, 2), 1e-6);
      EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(cost, b, 3, false), test::numericEuclideanJacobian<1>(cost, b, 3),
                           1e-6);
    }
  }
}

// The D109 point for pixels: with the body-frame twist frozen (predictPixel's J_y_T_ab as it is) the
// attitude column is wrong whenever v dt != 0; the corrected one is the derivative.
TEST(TargetCornersCostTest, AttitudeColumnWithoutTheShiftCorrectionWouldBeWrong) {
  const CalibrationTarget target = test::testAprilGrid(3, 2);
  const PinholeCamera camera = test::targetTestCameras()[0];
  const Scene s = scenes(target)[2];
  const auto exact = test::observeTarget(camera, target, s.T_tc);
  const TargetCornersAtVelocityCost cost = costOf(camera, target, s, exact, imageNoiseCovariance(1.0));
  const Blocks x(s);
  const Eigen::MatrixXd numeric = numericPoseJacobian(cost, x.pointers, 0);
  Eigen::MatrixXd frozen(cost.num_residuals(), 6);
  const double dt = shiftOf(s);
  const BodyTwist twist{s.omega_ba_b, s.T_ab.rotation().inverse().act(s.v_ba_a)};
  for (int i = 0; i < static_cast<int>(exact.size()); ++i) {
    CameraJacobians J;
    predictPixel(camera, s.T_ab, twist, dt, s.T_bc, target.corner(exact[i].id), &J);
    frozen.middleRows<2>(2 * i) = -J.J_y_T_ab;  // whitening is the identity here (sigma 1 px)
  }
  EXPECT_GT((frozen.leftCols<3>() - numeric.leftCols<3>()).cwiseAbs().maxCoeff(), 1.0);
  EXPECT_JACOBIAN_NEAR(frozen.rightCols<3>(), numeric.rightCols<3>(), 1e-6);
}

// A camera in the target's plane, looking along it: the corners behind it give zero rows, the others
// their usual residual; pixelErrors reports which.
TEST(TargetCornersCostTest, CornersBehindTheCameraGiveZeroRows) {
  const CalibrationTarget target = test::testAprilGrid(3, 2);
  const PinholeCamera camera = test::targetTestCameras()[0];
  // Optical axis along +x of the target at its centre's height: corners with x below the camera's
  // are behind it.
  const Eigen::Vector3d centre = test::targetCentre(target);
  const SE3 T_tc(SO3::Exp(Eigen::Vector3d(0, M_PI / 2, 0)), Eigen::Vector3d(centre.x(), centre.y(), -0.2));
  const Scene s = sceneWithCameraAt("in the plane", T_tc, SE3(), Eigen::Vector3d(0.3, 0, 0),
                                    Eigen::Vector3d(0, 0.2, 0), 0.0, kImageStampNs - 2'000'000);
  std::vector<CornerObservation> corners;
  for (int id = 0; id < target.cornerCount(); ++id) corners.push_back({id, Eigen::Vector2d(300.0, 200.0)});
  const TargetCornersAtVelocityCost cost = costOf(camera, target, s, corners, imageNoiseCovariance(1.0));
  const Blocks x(s);
  const std::vector<std::optional<Eigen::Vector2d>> errors = cost.pixelErrors(x.pointers.data());
  ASSERT_EQ(static_cast<int>(errors.size()), target.cornerCount());
  const Eigen::VectorXd r = residualWith(cost, x.pointers, 0, x.T_ab.data());
  std::vector<Eigen::MatrixXd> J;
  for (std::size_t k = 0; k < 4; ++k) J.push_back(ceresTangentJacobian(cost, x.pointers, k, k == 0 || k == 2));
  int behind = 0;
  for (int i = 0; i < target.cornerCount(); ++i) {
    const bool in_front = target.corner(i).x() > centre.x() + 1e-6;
    EXPECT_EQ(errors[i].has_value(), in_front) << "corner " << i;
    if (in_front) {
      EXPECT_GT(r.segment<2>(2 * i).norm(), 0.0);
      continue;
    }
    ++behind;
    EXPECT_EQ(r.segment<2>(2 * i).norm(), 0.0);
    for (const Eigen::MatrixXd& Jk : J) EXPECT_EQ(Jk.middleRows<2>(2 * i).norm(), 0.0) << "corner " << i;
  }
  EXPECT_GE(behind, 6);
  EXPECT_LE(behind, target.cornerCount() - 6);
}

// Monte Carlo check of the whitening: pixels drawn with covariance R, residuals at the true state
// have identity covariance (mean square 1 per axis, no correlation), for an isotropic and a
// correlated R. 400 images x 24 corners: each mean square has standard deviation sqrt(2 / 9600)
// = 0.014 and the mean product 0.010; the band is 4 of them.
TEST(TargetCornersCostTest, WhitenedResidualsHaveUnitCovariance) {
  const CalibrationTarget target = test::testAprilGrid(3, 2);
  const PinholeCamera camera = test::targetTestCameras()[1];
  const Scene s = scenes(target)[1];
  const Blocks x(s);
  for (const Eigen::Matrix2d& R : {imageNoiseCovariance(0.7), correlatedPixelCovariance()}) {
    std::mt19937 rng(1411);
    double uu = 0.0, vv = 0.0, uv = 0.0;
    int n = 0;
    for (int image = 0; image < 400; ++image) {
      const auto noisy = test::observeTarget(camera, target, s.T_tc, R, rng);
      const TargetCornersAtVelocityCost cost = costOf(camera, target, s, noisy, R);
      const Eigen::VectorXd r = residualWith(cost, x.pointers, 0, x.T_ab.data());
      for (int i = 0; i < cost.cornerCount(); ++i, ++n) {
        uu += r(2 * i) * r(2 * i);
        vv += r(2 * i + 1) * r(2 * i + 1);
        uv += r(2 * i) * r(2 * i + 1);
      }
    }
    ASSERT_EQ(n, 400 * target.cornerCount());
    EXPECT_NEAR(uu / n, 1.0, 4.0 * std::sqrt(2.0 / n));
    EXPECT_NEAR(vv / n, 1.0, 4.0 * std::sqrt(2.0 / n));
    EXPECT_NEAR(uv / n, 0.0, 4.0 * std::sqrt(1.0 / n));
  }
}

TEST(TargetCornersCostTest, RefusesNonFiniteParameters) {
  const CalibrationTarget target = test::testAprilGrid(3, 2);
  const PinholeCamera camera = test::targetTestCameras()[0];
  const Scene s = scenes(target)[0];
  std::mt19937 rng(11);
  const auto corners = test::observeTarget(camera, target, s.T_tc, Eigen::Matrix2d::Identity(), rng);
  const TargetCornersAtVelocityCost cost = costOf(camera, target, s, corners, imageNoiseCovariance(1.0));
  Blocks x(s);
  x.v_ba_a.x() = std::nan("");
  Eigen::VectorXd r(cost.num_residuals());
  EXPECT_FALSE(cost.Evaluate(x.pointers.data(), r.data(), nullptr));
}

TEST(TargetCornersCostTest, RejectsBadInput) {
  const CalibrationTarget target = test::testAprilGrid(3, 2);
  const PinholeCamera camera = test::targetTestCameras()[0];
  const Eigen::Matrix2d R = imageNoiseCovariance(1.0);
  const auto make = [&](const std::vector<CornerObservation>& corners, const Eigen::Matrix2d& covariance) {
    TargetCornersAtVelocityCost(camera, target, corners, covariance, Eigen::Vector3d::Zero(), 0, 0);
  };
  const Eigen::Vector2d px(100.0, 100.0);
  test::expectInvalidArgumentNaming([&] { make({}, R); }, "no corners");
  test::expectInvalidArgumentNaming([&] { make({{3, px}, {3, px}}, R); }, "corner 3 is listed twice");
  test::expectInvalidArgumentNaming([&] { make({{2, Eigen::Vector2d(std::nan(""), 1.0)}}, R); },
                                    "corner 2 has a non-finite pixel");
  test::expectInvalidArgumentNaming([&] { make({{0, px}}, -R); }, "pixel covariance");
  EXPECT_THROW(make({{target.cornerCount(), px}}, R), OutOfRange);
}

}  // namespace
}  // namespace obscal
