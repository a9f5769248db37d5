// The nominal IMU propagation: exact for zero-order-hold inputs, checked against an independent
// fine RK4 integration of the nonlinear kinematics; the Gamma2 closed form against quadrature.
#include "obscal/stm/imu_kinematics.h"

#include <gtest/gtest.h>

#include "imu_test_motion.h"
#include "obscal/core/errors.h"

namespace obscal {
namespace {

TEST(ImuKinematicsTest, ExactPropagationMatchesFineNonlinearIntegration) {
  const auto samples = test::variedImuSamples();
  const ImuState x0 = test::variedImuInitialState();
  const ImuNominalTrajectory nominal = propagateImu(x0, samples, standardGravity());
  const std::vector<ImuState> truth = test::trueImuKinematics(x0, samples, standardGravity(), 8);
  ASSERT_EQ(nominal.states.size(), truth.size());
  double max_error = 0.0;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    max_error = std::max(max_error, nominal.states[k].minus(truth[k]).cwiseAbs().maxCoeff());
  }
  // RK4 with 1/1600 s steps is accurate to ~1e-12 here; an error in Gamma1/Gamma2 would show at 1e-4.
  EXPECT_LT(max_error, 1e-9);
}

TEST(ImuKinematicsTest, Gamma2MatchesQuadratureOfItsIntegral) {
  // Gamma2(phi) = int_0^1 (1 - s) Exp(s phi) ds, by composite Simpson with 2000 panels.
  for (const Eigen::Vector3d& phi :
       {Eigen::Vector3d(1e-6, -2e-6, 0.5e-6), Eigen::Vector3d(4e-3, 7e-3, -5e-3), Eigen::Vector3d(0.006, 0.008, 0.0),
        Eigen::Vector3d(0.3, -0.4, 1.0), Eigen::Vector3d(-2.0, 1.5, 1.0)}) {
    const int n = 2000;
    Eigen::Matrix3d integral = Eigen::Matrix3d::Zero();
    for (int i = 0; i <= n; ++i) {
      const double s = static_cast<double>(i) / n;
      const double w = (i == 0 || i == n) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
      integral += w * (1.0 - s) * SO3::Exp(s * phi).matrix();
    }
    integral /= 3.0 * n;
    EXPECT_LT((so3Gamma2(phi) - integral).cwiseAbs().maxCoeff(), 1e-12) << "phi = " << phi.transpose();
  }
}

TEST(ImuKinematicsTest, RejectsBadInput) {
  const ImuState x0 = test::variedImuInitialState();
  auto samples = test::variedImuSamples(0.1);
  EXPECT_THROW(propagateImuState(x0, samples[0].sample, -1e-3), InvalidArgument);
  ImuSample nan_sample;
  nan_sample.gyro.x() = std::nan("");
  EXPECT_THROW(propagateImuState(x0, nan_sample, 1e-3), InvalidArgument);
  EXPECT_THROW(propagateImu(x0, {samples[0]}), InvalidArgument);
  samples[5].t_ns = samples[4].t_ns;
  EXPECT_THROW(propagateImu(x0, samples), InvalidArgument);

  ImuNominalTrajectory trajectory = propagateImu(x0, test::variedImuSamples(0.1));
  EXPECT_NO_THROW(trajectory.validate());
  trajectory.samples.pop_back();
  EXPECT_THROW(trajectory.validate(), InvalidArgument);
}

}  // namespace
}  // namespace obscal
