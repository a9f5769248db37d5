// Relative pose (odometry increment): the prediction against the group composition, its Jacobians
// and the error's Jacobian against central differences through SE3::plus/minus, and the covariance.
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "numerical_jacobian.h"
#include "obscal/core/errors.h"
#include "obscal/models/relative_pose.h"
#include "random_elements.h"

namespace obscal {
namespace {

using test::centralDifferenceJacobian;

struct PosePair {
  std::string name;
  SE3 T_ab_i;
  SE3 T_ab_j;
};

std::vector<PosePair> pairs() {
  std::mt19937 rng(307);
  const auto randomPose = [&](double angle) { return SE3::Exp(test::tangentWithAngle<SE3>(rng, angle)); };
  std::vector<PosePair> out{{"identity", SE3(), SE3()}};
  for (int k = 0; k < 3; ++k) out.push_back({"random", randomPose(1.5), randomPose(2.0)});
  out.push_back({"near pi", randomPose(M_PI - 1e-6), randomPose(M_PI - 1e-6)});
  const SE3 T = randomPose(1.0);
  out.push_back({"increment near pi", T, T * randomPose(M_PI - 1e-6)});
  return out;
}

TEST(RelativePoseTest, IsTheIncrementFromPoseIToPoseJ) {
  for (const PosePair& p : pairs()) {
    const SE3 y = predictRelativePose(p.T_ab_i, p.T_ab_j);
    EXPECT_TRUE((p.T_ab_i * y).isApprox(p.T_ab_j, 1e-12)) << p.name;
    EXPECT_LT((y.matrix() - p.T_ab_i.matrix().inverse() * p.T_ab_j.matrix()).cwiseAbs().maxCoeff(), 1e-12) << p.name;
  }
}

TEST(RelativePoseTest, JacobiansMatchCentralDifferences) {
  for (const PosePair& p : pairs()) {
    SCOPED_TRACE(p.name);
    RelativePoseJacobians J;
    predictRelativePose(p.T_ab_i, p.T_ab_j, &J);
    // The helper takes the output difference with SE3::minus: the split perturbation of y.
    EXPECT_JACOBIAN_NEAR(J.J_y_T_i, centralDifferenceJacobian([&](const SE3& T) {
      return predictRelativePose(T, p.T_ab_j);
    }, p.T_ab_i), 1e-6);
    EXPECT_JACOBIAN_NEAR(J.J_y_T_j, centralDifferenceJacobian([&](const SE3& T) {
      return predictRelativePose(p.T_ab_i, T);
    }, p.T_ab_j), 1e-6);
  }
}

TEST(RelativePoseTest, ErrorRoundTripsThroughPlus) {
  for (const PosePair& p : pairs()) {
    const SE3 predicted = predictRelativePose(p.T_ab_i, p.T_ab_j);
    const SE3 measured = predicted.plus((Vector6d() << 0.3, -0.2, 0.1, 0.5, 0.4, -0.3).finished());
    EXPECT_TRUE(predicted.plus(relativePoseError(measured, predicted)).isApprox(measured, 1e-12)) << p.name;
    EXPECT_LT(relativePoseError(predicted, predicted).norm(), 1e-12) << p.name;
  }
}

TEST(RelativePoseTest, ErrorJacobianMatchesCentralDifferencesAwayFromZeroError) {
  std::mt19937 rng(311);
  for (double error_angle : {0.0, 0.5, 2.5}) {
    SCOPED_TRACE(error_angle);
    const SE3 measured = SE3::Exp(test::tangentWithAngle<SE3>(rng, 1.2));
    Vector6d e;
    e << error_angle * test::randomUnitVector(rng), test::randomVector(rng, 3, 1.0);
    const SE3 predicted = measured.plus(-e);
    Matrix6d J_e_pred;
    relativePoseError(measured, predicted, &J_e_pred);
    EXPECT_JACOBIAN_NEAR(J_e_pred, centralDifferenceJacobian([&](const SE3& y) {
      return relativePoseError(measured, y);
    }, predicted), 1e-6);
  }
}

TEST(RelativePoseTest, CovarianceIsValidated) {
  const Matrix6d isotropic = relativePoseCovariance(0.1, 0.2);
  EXPECT_LT((isotropic.diagonal() - (Vector6d() << 0.01, 0.01, 0.01, 0.04, 0.04, 0.04).finished()).norm(), 1e-15);
  EXPECT_EQ(isotropic, Matrix6d(isotropic.diagonal().asDiagonal()));
  EXPECT_THROW(relativePoseCovariance(0.0, 0.2), InvalidArgument);
  EXPECT_THROW(relativePoseCovariance(0.1, -0.2), InvalidArgument);
  EXPECT_THROW(relativePoseCovariance(std::nan(""), 0.2), InvalidArgument);
  EXPECT_THROW(relativePoseCovariance(0.1, INFINITY), InvalidArgument);
  Matrix6d full = Matrix6d::Identity() * 0.01;
  full(0, 3) = full(3, 0) = 0.005;
  EXPECT_EQ(relativePoseCovariance(full), full);
  Matrix6d asymmetric = full;
  asymmetric(0, 3) = 0.0;
  EXPECT_THROW(relativePoseCovariance(asymmetric), InvalidArgument);
  Matrix6d indefinite = full;
  indefinite(0, 3) = indefinite(3, 0) = 0.02;
  EXPECT_THROW(relativePoseCovariance(indefinite), InvalidArgument);
  Matrix6d non_finite = full;
  non_finite(5, 5) = std::nan("");
  EXPECT_THROW(relativePoseCovariance(non_finite), InvalidArgument);
}

}  // namespace
}  // namespace obscal
