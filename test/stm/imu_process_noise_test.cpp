// Q_d against a Monte Carlo of the noisy propagation, and the noise-parameter contract.
#include "obscal/stm/imu_process_noise.h"

#include <random>

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include "imu_test_motion.h"
#include "obscal/core/errors.h"
#include "obscal/stm/imu_state_transition.h"

namespace obscal {
namespace {

TEST(ImuProcessNoiseTest, CovarianceMatchesMonteCarloOfNoisyPropagation) {
  // 0.5 s at 200 Hz; densities inflated over a real IMU's so that every block of the final
  // covariance is well above round-off, and sigma_a != sigma_ba so a noise in the wrong column of
  // L_c (the source's, docs/derivations.md (D16) difference 3) changes the velocity block by a factor of 9.
  const auto samples = test::variedImuSamples(0.5);
  const ImuState x0 = test::variedImuInitialState();
  const ImuNominalTrajectory nominal = propagateImu(x0, samples);
  ImuNoiseParameters noise;
  noise.gyroscope_noise_density = 4e-3;
  noise.accelerometer_noise_density = 2e-2;
  noise.gyroscope_random_walk = 2e-2;
  noise.accelerometer_random_walk = 6e-2;

  // P_{k+1} = Phi_k P_k Phi_k^T + Q_d,k from P_0 = 0.
  const std::vector<ImuErrorMatrix> Qd = imuDiscreteProcessNoise(nominal, noise);
  ImuErrorMatrix P = ImuErrorMatrix::Zero();
  for (std::size_t k = 0; k < Qd.size(); ++k) {
    const ImuErrorMatrix Phi = imuIntervalTransition(nominal.states[k], nominal.samples[k],
                                                     nominal.intervalDuration(k), nominal.g_a);
    P = Phi * P * Phi.transpose() + Qd[k];
  }

  // Discrete simulator (header of imu_process_noise.h): white noise std sigma / sqrt(h) held over
  // each interval, bias random-walk steps of std sigma sqrt(h) at the end of each interval.
  constexpr int kRuns = 2000;
  std::mt19937 rng(42);
  std::normal_distribution<double> normal;
  auto draw = [&](double std_dev) {
    Eigen::Vector3d sample = Eigen::Vector3d::Zero();
    for (int i = 0; i < 3; ++i) sample(i) = std_dev * normal(rng);
    return sample;
  };
  ImuErrorMatrix S = ImuErrorMatrix::Zero();
  for (int run = 0; run < kRuns; ++run) {
    ImuState x = x0;
    for (std::size_t k = 0; k < nominal.samples.size(); ++k) {
      const double h = nominal.intervalDuration(k);
      ImuSample u = nominal.samples[k];
      u.gyro += draw(noise.gyroscope_noise_density / std::sqrt(h));
      u.accel += draw(noise.accelerometer_noise_density / std::sqrt(h));
      x = propagateImuState(x, u, h, nominal.g_a);
      x.b_gyro += draw(noise.gyroscope_random_walk * std::sqrt(h));
      x.b_accel += draw(noise.accelerometer_random_walk * std::sqrt(h));
    }
    const ImuErrorVector e = x.minus(nominal.states.back());
    S += e * e.transpose();
  }
  S /= kRuns;

  // Whitened by P, the sample covariance is I up to sampling noise: off-diagonal entries have std
  // 1/sqrt(n) = 0.022, diagonal ones sqrt(2/n) = 0.032; 0.12 is > 3.7 of the larger.
  const Eigen::LLT<ImuErrorMatrix> llt(P);
  ASSERT_EQ(llt.info(), Eigen::Success);
  const ImuErrorMatrix Linv = llt.matrixL().solve(ImuErrorMatrix::Identity());
  const ImuErrorMatrix W = Linv * S * Linv.transpose();
  EXPECT_LT((W - ImuErrorMatrix::Identity()).cwiseAbs().maxCoeff(), 0.12) << "whitened sample covariance:\n" << W;
}

TEST(ImuProcessNoiseTest, ContinuousDensityUsesKalibrParameters) {
  // EuRoC MH_01's imu0.yaml (ADIS16448).
  ImuNoiseParameters noise;
  noise.gyroscope_noise_density = 1.6968e-04;
  noise.gyroscope_random_walk = 1.9393e-05;
  noise.accelerometer_noise_density = 2.0000e-3;
  noise.accelerometer_random_walk = 3.0000e-3;
  const ImuNoiseMatrix Qc = noise.continuousNoiseDensity();
  EXPECT_TRUE(Qc.isDiagonal(0.0));
  EXPECT_DOUBLE_EQ(Qc(0, 0), 1.6968e-04 * 1.6968e-04);
  EXPECT_DOUBLE_EQ(Qc(4, 4), 2.0e-3 * 2.0e-3);
  EXPECT_DOUBLE_EQ(Qc(8, 8), 1.9393e-05 * 1.9393e-05);
  EXPECT_DOUBLE_EQ(Qc(11, 11), 3.0e-3 * 3.0e-3);
}

TEST(ImuProcessNoiseTest, RejectsInvalidDensities) {
  ImuNoiseParameters noise;
  noise.accelerometer_random_walk = -1.0;
  EXPECT_THROW(noise.validate(), InvalidArgument);
  noise.accelerometer_random_walk = std::nan("");
  EXPECT_THROW(noise.continuousNoiseDensity(), InvalidArgument);
}

}  // namespace
}  // namespace obscal
