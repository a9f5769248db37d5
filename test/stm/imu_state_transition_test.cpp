// The IMU state transition matrices: the decisive nonlinear simulation (docs/derivations.md section 8), the
// agreement of the closed form (docs/derivations.md (D18), corrected) with RK4 integration of Phi_dot = F Phi,
// and their structure.
#include "obscal/stm/imu_state_transition.h"

#include <array>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "imu_test_motion.h"
#include "obscal/core/errors.h"
#include "obscal/stm/imu_error_dynamics.h"

namespace obscal {
namespace {

constexpr std::array<double, 3> kMagnitudes = {1e-2, 5e-3, 2.5e-3};

class ImuStmTest : public ::testing::Test {
 protected:
  void SetUp() override {
    samples_ = test::variedImuSamples();
    x0_ = test::variedImuInitialState();
    nominal_ = propagateImu(x0_, samples_, standardGravity());
    truth_ = test::trueImuKinematics(x0_, samples_, standardGravity(), 2);
  }

  // |x_N(x0 [+] dxi0) [-] x_N(x0) - Phi dxi0| at the final time, both runs by the independent
  // true-kinematics integrator.
  double mismatch(const ImuErrorMatrix& Phi, const ImuErrorVector& dxi0) const {
    const std::vector<ImuState> perturbed = test::trueImuKinematics(x0_.plus(dxi0), samples_, standardGravity(), 2);
    const ImuErrorVector error = perturbed.back().minus(truth_.back());
    return (error - Phi * dxi0).norm();
  }

  // The mismatch must be second order: it falls by ~4 per halving of the perturbation (ratio <
  // 0.3), unless the direction propagates exactly linearly (mismatch at round-off).
  void expectQuadraticMismatch(const ImuErrorMatrix& Phi, const ImuErrorVector& direction,
                               const std::string& label) const {
    std::array<double, kMagnitudes.size()> m{};
    for (std::size_t i = 0; i < kMagnitudes.size(); ++i) m[i] = mismatch(Phi, kMagnitudes[i] * direction);
    for (std::size_t i = 0; i + 1 < kMagnitudes.size(); ++i) {
      if (m[i] < 1e-11) continue;
      EXPECT_LT(m[i + 1] / m[i], 0.3) << label << ": mismatch " << m[i] << " -> " << m[i + 1];
    }
  }

  std::vector<StampedImuSample> samples_;
  ImuState x0_;
  ImuNominalTrajectory nominal_;
  std::vector<ImuState> truth_;
};

TEST_F(ImuStmTest, NonlinearSimulationErrorIsPhiTimesInitialErrorToSecondOrder) {
  const ImuErrorMatrix Phi = imuStateTransitions(nominal_).back();
  for (int i = 0; i < ImuIndex::kDof; ++i) {
    expectQuadraticMismatch(Phi, ImuErrorVector::Unit(i), "direction " + std::to_string(i));
  }
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 3; ++trial) {
    ImuErrorVector d;
    for (int i = 0; i < ImuIndex::kDof; ++i) d(i) = normal(rng);
    expectQuadraticMismatch(Phi, d.normalized(), "random direction " + std::to_string(trial));
  }
}

TEST_F(ImuStmTest, SeedPositionRowSignFailsTheNonlinearSimulation) {
  // Phi integrated from the source's F (D16 difference 1: +rbar^x Cbar in the position row) leaves a first-order
  // mismatch for gyro-bias errors: it only halves when the perturbation halves.
  ImuErrorMatrix Phi = ImuErrorMatrix::Identity();
  const Eigen::Vector3d g = standardGravity();
  auto seedF = [&](const ImuState& x) {
    ImuErrorMatrix F;
    imuErrorDynamics(x, g, &F);
    F.block<3, 3>(ImuIndex::kPosition, ImuIndex::kBiasGyro) *= -1.0;
    return F;
  };
  for (std::size_t k = 0; k < nominal_.samples.size(); ++k) {
    const double h = nominal_.intervalDuration(k);
    const ImuState& xk = nominal_.states[k];
    const ImuErrorMatrix F0 = seedF(xk);
    const ImuErrorMatrix Fm = seedF(propagateImuState(xk, nominal_.samples[k], 0.5 * h, g));
    const ImuErrorMatrix F1 = seedF(nominal_.states[k + 1]);
    const ImuErrorMatrix k1 = F0 * Phi, k2 = Fm * (Phi + 0.5 * h * k1), k3 = Fm * (Phi + 0.5 * h * k2),
                         k4 = F1 * (Phi + h * k3);
    Phi += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  const ImuErrorVector direction = ImuErrorVector::Unit(ImuIndex::kBiasGyro + 2);
  const double coarse = mismatch(Phi, kMagnitudes[1] * direction);
  const double fine = mismatch(Phi, kMagnitudes[2] * direction);
  EXPECT_GT(fine / coarse, 0.45) << "mismatch " << coarse << " -> " << fine;
}

TEST_F(ImuStmTest, ClosedFormMatchesIntegration) {
  const std::vector<ImuErrorMatrix> closed = imuStateTransitions(nominal_);
  const std::vector<ImuErrorMatrix> integrated = imuStateTransitionsIntegrated(nominal_, 2);
  ASSERT_EQ(closed.size(), nominal_.states.size());
  ASSERT_EQ(integrated.size(), closed.size());
  double max_difference = 0.0;
  for (std::size_t k = 0; k < closed.size(); ++k) {
    max_difference = std::max(max_difference, (closed[k] - integrated[k]).cwiseAbs().maxCoeff());
  }
  // Entries reach ~20; RK4 at 400 Hz is accurate to ~1e-9 of that.
  EXPECT_LT(max_difference, 1e-7);
  EXPECT_GT(closed.back().cwiseAbs().maxCoeff(), 1.0);  // a non-trivial Phi
}

TEST_F(ImuStmTest, ClosedFormComposesOverIntervals) {
  // Phi(t_k, t_0) = Phi(t_k, t_{k-1}) Phi(t_{k-1}, t_0): the cumulative integrals agree with the
  // product of one-interval closed forms.
  const std::vector<ImuErrorMatrix> closed = imuStateTransitions(nominal_);
  ImuErrorMatrix product = ImuErrorMatrix::Identity();
  for (std::size_t k = 0; k < nominal_.samples.size(); ++k) {
    product = imuIntervalTransition(nominal_.states[k], nominal_.samples[k], nominal_.intervalDuration(k),
                                    nominal_.g_a) *
              product;
    ASSERT_LT((product - closed[k + 1]).cwiseAbs().maxCoeff(), 1e-9) << "k = " << k + 1;
  }
}

TEST_F(ImuStmTest, HasTheBlockStructureOfSeedEq70) {
  using I = ImuIndex;
  const std::vector<ImuErrorMatrix> Phis = imuStateTransitions(nominal_);
  EXPECT_TRUE(Phis.front().isIdentity(0.0));
  const ImuErrorMatrix& Phi = Phis.back();
  const double T = toSeconds(nominal_.t_ns.back() - nominal_.t_ns.front());
  const Eigen::Matrix3d G = skew(nominal_.g_a);
  EXPECT_TRUE((Phi.bottomRows<6>() == ImuErrorMatrix::Identity().bottomRows<6>()));  // eq. 66
  EXPECT_TRUE((Phi.block<3, 9>(I::kPhi, 0) == ImuErrorMatrix::Identity().block<3, 9>(0, 0)));
  EXPECT_LT((Phi.block<3, 3>(I::kVelocity, I::kPhi) - T * G).norm(), 1e-12);              // t g^x
  EXPECT_LT((Phi.block<3, 3>(I::kPosition, I::kPhi) - 0.5 * T * T * G).norm(), 1e-12);    // t^2/2 g^x
  EXPECT_LT((Phi.block<3, 3>(I::kPosition, I::kVelocity) - T * Eigen::Matrix3d::Identity()).norm(), 1e-12);
  // Phi_14 = Phi_25 = -int Cbar (eq. 71).
  EXPECT_LT((Phi.block<3, 3>(I::kPhi, I::kBiasGyro) - Phi.block<3, 3>(I::kVelocity, I::kBiasAccel)).norm(), 1e-15);
}

TEST_F(ImuStmTest, RejectsMalformedInput) {
  ImuNominalTrajectory broken = nominal_;
  broken.t_ns[3] = broken.t_ns[2];
  EXPECT_THROW(imuStateTransitions(broken), InvalidArgument);
  EXPECT_THROW(imuStateTransitionsIntegrated(nominal_, 0), InvalidArgument);
}

}  // namespace
}  // namespace obscal
