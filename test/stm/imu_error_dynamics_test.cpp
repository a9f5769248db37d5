// F_c and L_c against central differences of the true nonlinear continuous error dynamics,
// taken through the project's perturbation (ImuState::plus/minus).
#include "obscal/stm/imu_error_dynamics.h"

#include <gtest/gtest.h>

#include "imu_test_motion.h"
#include "numerical_jacobian.h"

namespace obscal {
namespace {

// d/dt (x(t) [-] xbar(t)) at t = 0, x(0) = xbar [+] dxi, x driven by noise w and xbar by none:
// a central difference in time over +-tau of the true kinematics (RK4 steps, test/support/imu_test_motion.h).
ImuErrorVector trueErrorRate(const ImuState& xbar, const ImuSample& u, const Eigen::Vector3d& g,
                             const ImuErrorVector& dxi, const ImuNoiseVector& w) {
  constexpr double kTau = 1e-4;
  const test::RawImuState x0 = test::toRaw(xbar.plus(dxi));
  const test::RawImuState xbar0 = test::toRaw(xbar);
  auto errorAt = [&](double tau) {
    const ImuState x = test::fromRaw(test::rk4Step(x0, u, w, g, tau));
    const ImuState xb = test::fromRaw(test::rk4Step(xbar0, u, ImuNoiseVector::Zero(), g, tau));
    return ImuErrorVector(x.minus(xb));
  };
  return (errorAt(kTau) - errorAt(-kTau)) / (2.0 * kTau);
}

class ImuErrorDynamicsTest : public ::testing::Test {
 protected:
  ImuState xbar_ = test::variedImuInitialState();
  ImuSample u_ = test::variedImuSamples(0.1)[7].sample;
  Eigen::Vector3d g_ = standardGravity();
};

TEST_F(ImuErrorDynamicsTest, StateJacobianMatchesNumericalDifferentiation) {
  ImuErrorMatrix F;
  imuErrorDynamics(xbar_, g_, &F);
  const Eigen::MatrixXd F_numeric = test::centralDifferenceJacobian(
      [&](const ImuErrorVector& dxi) { return trueErrorRate(xbar_, u_, g_, dxi, ImuNoiseVector::Zero()); },
      ImuErrorVector::Zero().eval(), 1e-4);
  EXPECT_JACOBIAN_NEAR(F, F_numeric, 1e-5);
}

TEST_F(ImuErrorDynamicsTest, NoiseJacobianMatchesNumericalDifferentiation) {
  ImuNoiseJacobian L;
  imuErrorDynamics(xbar_, g_, nullptr, &L);
  const Eigen::MatrixXd L_numeric = test::centralDifferenceJacobian(
      [&](const ImuNoiseVector& w) { return trueErrorRate(xbar_, u_, g_, ImuErrorVector::Zero(), w); },
      ImuNoiseVector::Zero().eval(), 1e-4);
  EXPECT_JACOBIAN_NEAR(L, L_numeric, 1e-5);
}

TEST_F(ImuErrorDynamicsTest, SeedPositionRowAndNoiseColumnDisagreeWithNumericalDifferentiation) {
  // The source derivation's versions (docs/derivations.md (D16), differences 1-3: +rbar^x Cbar in the
  // position row of F and L; the velocity row's -Cbar under w_baccel) are rejected by the same
  // numerical derivatives.
  using I = ImuIndex;
  ImuErrorMatrix F_seed;
  ImuNoiseJacobian L_seed;
  imuErrorDynamics(xbar_, g_, &F_seed, &L_seed);
  F_seed.block<3, 3>(I::kPosition, I::kBiasGyro) *= -1.0;
  L_seed.block<3, 3>(I::kPosition, I::kNoiseGyro) *= -1.0;
  L_seed.block<3, 3>(I::kVelocity, I::kNoiseBiasAccel) = L_seed.block<3, 3>(I::kVelocity, I::kNoiseAccel);
  L_seed.block<3, 3>(I::kVelocity, I::kNoiseAccel).setZero();
  const Eigen::MatrixXd F_numeric = test::centralDifferenceJacobian(
      [&](const ImuErrorVector& dxi) { return trueErrorRate(xbar_, u_, g_, dxi, ImuNoiseVector::Zero()); },
      ImuErrorVector::Zero().eval(), 1e-4);
  const Eigen::MatrixXd L_numeric = test::centralDifferenceJacobian(
      [&](const ImuNoiseVector& w) { return trueErrorRate(xbar_, u_, g_, ImuErrorVector::Zero(), w); },
      ImuNoiseVector::Zero().eval(), 1e-4);
  const auto F_pos_bg = [](const Eigen::MatrixXd& M) { return M.block<3, 3>(I::kPosition, I::kBiasGyro).eval(); };
  EXPECT_GT((F_pos_bg(F_seed) - F_pos_bg(F_numeric)).cwiseAbs().maxCoeff(), 1.0);
  EXPECT_GT((L_seed.block<3, 3>(I::kVelocity, I::kNoiseAccel) -
             L_numeric.block<3, 3>(I::kVelocity, I::kNoiseAccel))
                .cwiseAbs()
                .maxCoeff(),
            0.5);
}

}  // namespace
}  // namespace obscal
