// SE(3) kinematics driven by body velocity (docs/derivations.md (D20)): exact propagation, identity STM by
// nonlinear simulation, and L_c against numerical differentiation.
#include "obscal/stm/se3_kinematics.h"

#include <array>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "numerical_jacobian.h"
#include "obscal/core/errors.h"
#include "obscal/core/skew.h"

namespace obscal {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;

// One RK4 step of T_dot = T varpi^ on the 4x4 matrix, independent of SE3::Exp.
Eigen::Matrix4d rk4Step(const Eigen::Matrix4d& T, const BodyTwist& twist, double h) {
  Eigen::Matrix4d W = Eigen::Matrix4d::Zero();
  W.topLeftCorner<3, 3>() = skew(twist.omega_ba_b);
  W.topRightCorner<3, 1>() = twist.v_ba_b;
  const Eigen::Matrix4d k1 = T * W, k2 = (T + 0.5 * h * k1) * W, k3 = (T + 0.5 * h * k2) * W, k4 = (T + h * k3) * W;
  return T + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

std::vector<BodyTwist> variedTwists() {
  std::vector<BodyTwist> twists;
  for (int k = 0; k < 400; ++k) {  // 2 s at 200 Hz
    const double t = k / 200.0;
    BodyTwist w;
    w.omega_ba_b = Eigen::Vector3d(0.7 * std::sin(1.1 * t), 0.5 * std::cos(0.6 * t) + 0.2, 0.8 * std::sin(1.9 * t));
    w.v_ba_b = Eigen::Vector3d(1.0 + 0.5 * std::sin(0.8 * t), 0.3 * std::cos(1.4 * t), 0.2 * std::sin(2.3 * t));
    twists.push_back(w);
  }
  return twists;
}

const SE3 kInitialPose(SO3::Exp(Eigen::Vector3d(-0.4, 0.2, 0.9)), Eigen::Vector3d(4.0, 1.0, -2.0));
constexpr double kDt = 1.0 / 200.0;

TEST(Se3KinematicsTest, PropagationMatchesFineIntegration) {
  Eigen::Matrix4d T = kInitialPose.matrix();
  SE3 X = kInitialPose;
  for (const BodyTwist& w : variedTwists()) {
    X = propagateSe3(X, w, kDt);
    for (int j = 0; j < 10; ++j) T = rk4Step(T, w, kDt / 10);
  }
  EXPECT_LT((X.matrix() - T).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(Se3KinematicsTest, NonlinearSimulationKeepsTheLeftErrorConstant) {
  // The STM is the identity for any perturbation size, not just to first order.
  const SE3::Jacobian Phi = se3StateTransition();
  const std::vector<BodyTwist> twists = variedTwists();
  auto propagate = [&](SE3 T) {
    for (const BodyTwist& w : twists) T = propagateSe3(T, w, kDt);
    return T;
  };
  const SE3 nominal = propagate(kInitialPose);
  for (int i = 0; i < SE3::kDof; ++i) {
    for (double magnitude : {0.3, 1e-2, 5e-3, 2.5e-3}) {
      const Vector6d d0 = magnitude * Vector6d::Unit(i);
      const Vector6d d = propagate(kInitialPose.plus(d0)).minus(nominal);
      EXPECT_LT((d - Phi * d0).norm(), 1e-10) << "direction " << i << ", magnitude " << magnitude;
    }
  }
  EXPECT_TRUE(extrinsicStateTransition().isIdentity(0.0));
}

TEST(Se3KinematicsTest, ErrorDynamicsMatchNumericalDifferentiation) {
  // d/dt (T(t) [-] Tbar(t)) at t = 0 with T(0) = Tbar [+] dxi, T driven by twist + noise.
  const BodyTwist twist = variedTwists()[37];
  auto errorRate = [&](const Vector6d& dxi, const Vector6d& noise) {
    constexpr double kTau = 1e-4;
    BodyTwist noisy = twist;
    noisy.omega_ba_b += noise.head<3>();
    noisy.v_ba_b += noise.tail<3>();
    auto errorAt = [&](double tau) {
      const SE3 T = SE3::fromMatrix(rk4Step(kInitialPose.plus(dxi).matrix(), noisy, tau));
      const SE3 Tbar = SE3::fromMatrix(rk4Step(kInitialPose.matrix(), twist, tau));
      return Vector6d(T.minus(Tbar));
    };
    return Vector6d((errorAt(kTau) - errorAt(-kTau)) / (2.0 * kTau));
  };
  SE3::Jacobian F, L;
  se3ErrorDynamics(kInitialPose, &F, &L);
  const Eigen::MatrixXd F_numeric = test::centralDifferenceJacobian(
      [&](const Vector6d& dxi) { return errorRate(dxi, Vector6d::Zero()); }, Vector6d::Zero().eval(), 1e-4);
  const Eigen::MatrixXd L_numeric = test::centralDifferenceJacobian(
      [&](const Vector6d& w) { return errorRate(Vector6d::Zero(), w); }, Vector6d::Zero().eval(), 1e-4);
  EXPECT_JACOBIAN_NEAR(F, F_numeric, 1e-6);
  EXPECT_JACOBIAN_NEAR(L, L_numeric, 1e-6);
}

TEST(Se3KinematicsTest, RejectsBadInput) {
  EXPECT_THROW(propagateSe3(kInitialPose, BodyTwist{}, -1.0), InvalidArgument);
  BodyTwist bad;
  bad.v_ba_b.y() = std::nan("");
  EXPECT_THROW(propagateSe3(kInitialPose, bad, kDt), InvalidArgument);
}

}  // namespace
}  // namespace obscal
