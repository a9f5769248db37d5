// Global pose and global position models: analytic Jacobians against central differences through
// the project's perturbations, and the first-order time shift against exact motion.
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "numerical_jacobian.h"
#include "obscal/core/errors.h"
#include "obscal/models/global_pose.h"
#include "obscal/models/global_position.h"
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
};

std::vector<Case> cases() {
  std::mt19937 rng(101);
  std::vector<Case> out;
  out.push_back({"identity", SE3(), SE3(), BodyTwist{}, 0.0});
  for (int k = 0; k < 4; ++k) {
    BodyTwist twist{test::randomVector(rng, 3, 1.5), test::randomVector(rng, 3, 2.0)};
    out.push_back({"random", SE3::Exp(test::tangentWithAngle<SE3>(rng, 1.3)), SE3::Exp(test::tangentWithAngle<SE3>(rng, 0.8)),
                   twist, test::randomVector(rng, 1, 0.2)(0)});
  }
  // Near-singular: rotations within 1e-6 of pi, large offset, fast rotation.
  out.push_back({"near pi", SE3::Exp(test::tangentWithAngle<SE3>(rng, M_PI - 1e-6)),
                 SE3::Exp(test::tangentWithAngle<SE3>(rng, M_PI - 1e-6)),
                 BodyTwist{Eigen::Vector3d(0, 0, 6.0), Eigen::Vector3d(3, 0, 0)}, 0.5});
  return out;
}

TEST(GlobalPoseTest, WithoutTimeOffsetIsTheComposition) {
  for (const Case& c : cases()) {
    EXPECT_TRUE(predictGlobalPose(c.T_ab, c.twist, 0.0, c.T_bc).isApprox(c.T_ab * c.T_bc, 1e-12)) << c.name;
  }
}

TEST(GlobalPoseTest, JacobiansMatchCentralDifferences) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    GlobalPoseJacobians J;
    const SE3 y0 = predictGlobalPose(c.T_ab, c.twist, c.dt_s, c.T_bc, &J);
    // Output perturbation of the model: rotation left, position additive = globalPoseError(y, y0).
    const auto error = [&](const SE3& y) { return globalPoseError(y, y0); };
    EXPECT_JACOBIAN_NEAR(J.J_y_T_ab, centralDifferenceJacobian([&](const SE3& T) {
      return error(predictGlobalPose(T, c.twist, c.dt_s, c.T_bc));
    }, c.T_ab), 1e-6);
    EXPECT_JACOBIAN_NEAR(J.J_y_T_bc, centralDifferenceJacobian([&](const SE3& T) {
      return error(predictGlobalPose(c.T_ab, c.twist, c.dt_s, T));
    }, c.T_bc), 1e-6);
    EXPECT_JACOBIAN_NEAR(J.J_y_dt, centralDifferenceJacobian([&](double dt) {
      return error(predictGlobalPose(c.T_ab, c.twist, dt, c.T_bc));
    }, c.dt_s), 1e-6);
  }
}

TEST(GlobalPoseTest, ErrorJacobianMatchesCentralDifferences) {
  std::mt19937 rng(103);
  const SE3 measured = SE3::Exp(test::tangentWithAngle<SE3>(rng, 1.0));
  const SE3 predicted = measured.plus(test::randomVector(rng, 6, 0.4));
  Matrix6d J_e_pred;
  globalPoseError(measured, predicted, &J_e_pred);
  // The predicted pose is perturbed as the model's output: rotation left, position additive.
  const auto perturbed = [&](const Vector6d& d) {
    return SE3(SO3::Exp(d.head<3>()) * predicted.rotation(), predicted.translation() + d.tail<3>());
  };
  EXPECT_JACOBIAN_NEAR(J_e_pred, centralDifferenceJacobian([&](const Vector6d& d) {
    return globalPoseError(measured, perturbed(d));
  }, Vector6d::Zero().eval()), 1e-6);
}

TEST(GlobalPoseTest, FirstOrderShiftErrorIsQuadraticInTheOffset) {
  // Exact motion with constant body twist: T(t_k + dt) = T(t_k) Exp_SE3(dt (omega, v)) in the
  // body frame. The first-order shift must be O(dt^2) off.
  const SE3 T_ab(SO3::Exp(Eigen::Vector3d(0.2, -0.4, 1.0)), Eigen::Vector3d(1, 2, 3));
  const SE3 T_bc(SO3::Exp(Eigen::Vector3d(0.1, 0.0, -0.3)), Eigen::Vector3d(0.3, -0.1, 0.2));
  const BodyTwist twist{Eigen::Vector3d(0.3, -0.2, 0.8), Eigen::Vector3d(1.5, 0.2, -0.1)};
  const auto gap = [&](double dt) {
    SE3::Tangent xi;
    xi << twist.omega_ba_b * dt, twist.v_ba_b * dt;
    const SE3 exact = T_ab * SE3::Exp(xi) * T_bc;
    return globalPoseError(exact, predictGlobalPose(T_ab, twist, dt, T_bc)).norm();
  };
  EXPECT_LT(gap(0.01), 1e-3);
  EXPECT_NEAR(gap(0.01) / gap(0.005), 4.0, 0.2);
}

TEST(GlobalPositionTest, IsThePositionPartOfTheGlobalPose) {
  for (const Case& c : cases()) {
    const Eigen::Vector3d y = predictGlobalPosition(c.T_ab, c.twist, c.dt_s, c.T_bc.translation());
    EXPECT_LT((y - predictGlobalPose(c.T_ab, c.twist, c.dt_s, c.T_bc).translation()).norm(), 1e-12) << c.name;
  }
}

TEST(GlobalPositionTest, JacobiansMatchCentralDifferences) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    const Eigen::Vector3d r_cb_b = c.T_bc.translation();
    GlobalPositionJacobians J;
    predictGlobalPosition(c.T_ab, c.twist, c.dt_s, r_cb_b, &J);
    EXPECT_JACOBIAN_NEAR(J.J_y_T_ab, centralDifferenceJacobian([&](const SE3& T) {
      return predictGlobalPosition(T, c.twist, c.dt_s, r_cb_b);
    }, c.T_ab), 1e-6);
    EXPECT_JACOBIAN_NEAR(J.J_y_r_cb_b, centralDifferenceJacobian([&](const Eigen::Vector3d& r) {
      return predictGlobalPosition(c.T_ab, c.twist, c.dt_s, r);
    }, r_cb_b), 1e-6);
    EXPECT_JACOBIAN_NEAR(J.J_y_dt, centralDifferenceJacobian([&](double dt) {
      return predictGlobalPosition(c.T_ab, c.twist, dt, r_cb_b);
    }, c.dt_s), 1e-6);
  }
}

TEST(MeasurementCovarianceTest, RejectsInvalidCovariances) {
  EXPECT_THROW(globalPoseCovariance(0.0, 0.01), InvalidArgument);
  EXPECT_THROW(globalPoseCovariance(0.01, -1.0), InvalidArgument);
  EXPECT_THROW(globalPoseCovariance(std::nan(""), 0.01), InvalidArgument);
  EXPECT_THROW(globalPoseCovariance(0.01, std::numeric_limits<double>::infinity()), InvalidArgument);
  EXPECT_NO_THROW(validateCovariance(globalPoseCovariance(0.01, 0.02), "pose"));
  Eigen::Matrix3d not_pd = Eigen::Matrix3d::Identity();
  not_pd(2, 2) = 0.0;
  EXPECT_THROW(validateCovariance(not_pd, "position"), InvalidArgument);
  Eigen::Matrix3d asymmetric = Eigen::Matrix3d::Identity();
  asymmetric(0, 1) = 0.5;
  EXPECT_THROW(validateCovariance(asymmetric, "position"), InvalidArgument);
  Eigen::Matrix3d nan = Eigen::Matrix3d::Identity();
  nan(1, 1) = std::nan("");
  EXPECT_THROW(validateCovariance(nan, "position"), InvalidArgument);
}

}  // namespace
}  // namespace obscal
