// IMU preintegration (imu_preintegration.h, docs/derivations.md (D77)-(D81)): the increment against the
// project's exact propagation, its covariance against a Monte Carlo of noisy integrations, its bias
// Jacobian against re-integration at perturbed biases.
#include "obscal/stm/imu_preintegration.h"

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include "expect_invalid_argument.h"
#include "imu_test_motion.h"
#include "obscal/stm/imu_kinematics.h"

namespace obscal {
namespace {

using test::expectInvalidArgumentNaming;
using Vector9 = Eigen::Matrix<double, 9, 1>;

ImuNoiseDensities someNoise() {
  ImuNoiseDensities n;
  n.gyroscope_noise_density = 2e-3;
  n.gyroscope_random_walk = 2e-4;
  n.accelerometer_noise_density = 2e-2;
  n.accelerometer_random_walk = 3e-3;
  return n;
}

ImuPreintegration preintegrate(const std::vector<StampedImuSample>& samples, const Eigen::Vector3d& b_gyro,
                               const Eigen::Vector3d& b_accel, const ImuNoiseDensities& noise = someNoise()) {
  return test::preintegrateSamples(samples, b_gyro, b_accel, noise);
}

// Random inputs at irregular stamps (1-9 ms apart), fast rotation (up to 3 rad/s per axis).
std::vector<StampedImuSample> randomSamples(std::mt19937& rng, int count) {
  std::uniform_real_distribution<double> gyro(-3.0, 3.0), accel(-12.0, 12.0), gap_ms(1.0, 9.0);
  std::vector<StampedImuSample> samples;
  Timestamp t = fromSeconds(3.0);
  for (int k = 0; k < count; ++k) {
    StampedImuSample s;
    s.t_ns = t;
    s.sample.gyro = Eigen::Vector3d(gyro(rng), gyro(rng), gyro(rng));
    s.sample.accel = Eigen::Vector3d(accel(rng), accel(rng), accel(rng));
    samples.push_back(s);
    t += fromSeconds(gap_ms(rng) * 1e-3);
  }
  return samples;
}

void expectStatesNear(const ImuState& actual, const ImuState& expected, double tolerance) {
  EXPECT_LT((actual.C_ab().matrix() - expected.C_ab().matrix()).cwiseAbs().maxCoeff(), tolerance);
  EXPECT_LT((actual.v_ba_a() - expected.v_ba_a()).cwiseAbs().maxCoeff(), tolerance);
  EXPECT_LT((actual.r_ba_a() - expected.r_ba_a()).cwiseAbs().maxCoeff(), tolerance);
  EXPECT_EQ(actual.b_gyro, expected.b_gyro);
  EXPECT_EQ(actual.b_accel, expected.b_accel);
}

TEST(ImuPreintegrationTest, NoiseFreePredictEqualsPropagateImu) {
  // The varied motion of the stm tests (2 s, 200 Hz, far from the origin, non-zero biases) and
  // random fast inputs at irregular stamps, with a tilted gravity.
  std::mt19937 rng(77);
  const Eigen::Vector3d g_a = SO3::Exp(Eigen::Vector3d(0.1, -0.2, 0.0)).act(standardGravity());
  const ImuState x0 = test::variedImuInitialState();
  for (const std::vector<StampedImuSample>& samples : {test::variedImuSamples(), randomSamples(rng, 300)}) {
    const ImuPreintegration pre = preintegrate(samples, x0.b_gyro, x0.b_accel);
    const ImuNominalTrajectory truth = propagateImu(x0, samples, g_a);
    EXPECT_NEAR(pre.duration_s(), toSeconds(samples.back().t_ns - samples.front().t_ns), 1e-12);
    expectStatesNear(pre.predict(x0, g_a), truth.states.back(), 1e-9);
    // The increment in the frame of x0 (D78).
    const Eigen::Matrix3d& C_i = x0.C_ab().matrix();
    const ImuState& xj = truth.states.back();
    const double T = pre.duration_s();
    EXPECT_LT((pre.deltaRotation().matrix() - C_i.transpose() * xj.C_ab().matrix()).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((pre.deltaVelocity() - C_i.transpose() * (xj.v_ba_a() - x0.v_ba_a() - g_a * T)).norm(), 1e-9);
    EXPECT_LT((pre.deltaPosition() -
               C_i.transpose() * (xj.r_ba_a() - x0.r_ba_a() - x0.v_ba_a() * T - 0.5 * T * T * g_a)).norm(),
              1e-9);
  }
}

TEST(ImuPreintegrationTest, ZeroDurationSampleChangesNothing) {
  ImuPreintegration pre(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), someNoise());
  ImuSample u;
  u.gyro = Eigen::Vector3d(1, 2, 3);
  u.accel = Eigen::Vector3d(0, 0, 9.8);
  pre.integrate(u, 0.0);
  EXPECT_EQ(pre.duration_s(), 0.0);
  EXPECT_TRUE(pre.delta().isApprox(SE23::Identity(), 0.0));
  EXPECT_EQ(pre.covariance(), Matrix9d::Zero());
  EXPECT_EQ(pre.biasJacobian(), Matrix96d::Zero());
}

// Noisy integrations: per sample, white noise of standard deviation density / sqrt(dt) on each axis,
// held over the sample (as tools/simulation discretises). The error DX_noisy [-] DX_true of 2000 runs
// of 0.3 s at 200 Hz must have the covariance the preintegration predicts: mean NEES in the chi-square
// band of 9 x 2000 degrees of freedom (3.3 sigma: 9 +- 0.31) and whitened sample covariance I within
// 0.12 (about 5 standard errors of an entry, sqrt(2/2000) = 0.032 on the diagonal).
TEST(ImuPreintegrationTest, CovarianceMatchesMonteCarloOfNoisyIntegrations) {
  const std::vector<StampedImuSample> samples = test::variedImuSamples(0.3, 200.0);
  const ImuState x0 = test::variedImuInitialState();
  const ImuNoiseDensities noise = someNoise();
  const ImuPreintegration truth = preintegrate(samples, x0.b_gyro, x0.b_accel, noise);
  const Matrix9d P = truth.covariance();
  const Eigen::LLT<Matrix9d> llt(P);
  ASSERT_EQ(llt.info(), Eigen::Success);
  const Matrix9d L_inv = llt.matrixL().solve(Matrix9d::Identity());

  constexpr int kRuns = 2000;
  std::mt19937 rng(2024);
  double nees_sum = 0.0;
  double nees_sum_scaled = 0.0;  // the same errors against a covariance 10 % too large
  Matrix9d whitened_second_moment = Matrix9d::Zero();
  for (int run = 0; run < kRuns; ++run) {
    const ImuPreintegration noisy = preintegrate(test::withWhiteImuNoise(samples, noise, rng), x0.b_gyro, x0.b_accel, noise);
    const Vector9 e = noisy.delta().minus(truth.delta());
    const Vector9 w = L_inv * e;
    nees_sum += w.squaredNorm();
    nees_sum_scaled += w.squaredNorm() / 1.1;
    whitened_second_moment += w * w.transpose();
  }
  const double nees = nees_sum / kRuns;
  const double band = 3.3 * std::sqrt(2.0 * 9.0 / kRuns);
  EXPECT_NEAR(nees, 9.0, band);
  EXPECT_LT((whitened_second_moment / kRuns - Matrix9d::Identity()).cwiseAbs().maxCoeff(), 0.12);
  // The band is narrow enough to reject a covariance 10 % off.
  EXPECT_GT(std::abs(nees_sum_scaled / kRuns - 9.0), band);
}

// J against re-integration at perturbed biases: DX(b + eps d) [-] DX(b) - J eps d is second order,
// so halving eps quarters it (D81); along the accelerometer bias alone it is zero (the increment is
// affine in b_a). Each bias axis and a mixed direction.
TEST(ImuPreintegrationTest, BiasJacobianMatchesReintegrationToFirstOrder) {
  const std::vector<StampedImuSample> samples = test::variedImuSamples(1.0, 200.0);
  const ImuState x0 = test::variedImuInitialState();
  const ImuPreintegration base = preintegrate(samples, x0.b_gyro, x0.b_accel);
  std::vector<Eigen::Matrix<double, 6, 1>> directions;
  for (int i = 0; i < 6; ++i) directions.push_back(Eigen::Matrix<double, 6, 1>::Unit(i));
  directions.push_back((Eigen::Matrix<double, 6, 1>() << 0.3, -0.5, 0.2, 1.0, -0.7, 0.4).finished());
  for (const auto& d : directions) {
    const auto mismatch = [&](double eps) {
      const Eigen::Matrix<double, 6, 1> db = eps * d;
      const ImuPreintegration moved = preintegrate(samples, x0.b_gyro + db.head<3>(), x0.b_accel + db.tail<3>());
      const Vector9 actual = moved.delta().minus(base.delta());
      const Vector9 linear = base.biasJacobian() * db;
      EXPECT_GT(actual.norm(), 0.0);
      return (actual - linear).norm() / linear.norm();
    };
    const double coarse = mismatch(2e-2);
    const double fine = mismatch(1e-2);
    if (d.head<3>().isZero()) {
      // The increment is affine in the accelerometer bias (DC does not depend on it): exact.
      EXPECT_LT(coarse, 1e-9) << d.transpose();
      continue;
    }
    EXPECT_LT(coarse, 0.05) << d.transpose();
    EXPECT_NEAR(fine / coarse, 0.5, 0.02) << "relative mismatch must halve (absolute: quarter), direction "
                                          << d.transpose();
  }
  // The first-order correction equals the re-integration to second order.
  const Eigen::Vector3d dbg(0.004, -0.003, 0.002), dba(0.03, 0.02, -0.04);
  const ImuPreintegration moved = preintegrate(samples, x0.b_gyro + dbg, x0.b_accel + dba);
  EXPECT_LT(moved.delta().minus(base.correctedDelta(x0.b_gyro + dbg, x0.b_accel + dba)).norm(),
            1e-2 * moved.delta().minus(base.delta()).norm());
}

TEST(ImuPreintegrationTest, InvalidInputThrowsNamingTheValue) {
  const double nan = std::nan("");
  ImuPreintegration pre(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), someNoise());
  ImuSample u;
  expectInvalidArgumentNaming([&] { pre.integrate(u, -0.005); }, "dt_s must be finite and >= 0, got -0.005");
  expectInvalidArgumentNaming([&] { pre.integrate(u, std::numeric_limits<double>::infinity()); }, "dt_s");
  expectInvalidArgumentNaming([&] { pre.integrate(u, nan); }, "dt_s");
  ImuSample bad_gyro;
  bad_gyro.gyro(1) = nan;
  expectInvalidArgumentNaming([&] { pre.integrate(bad_gyro, 0.005); }, "gyro sample");
  ImuSample bad_accel;
  bad_accel.accel(2) = std::numeric_limits<double>::infinity();
  expectInvalidArgumentNaming([&] { pre.integrate(bad_accel, 0.005); }, "accelerometer sample");
  EXPECT_EQ(pre.duration_s(), 0.0);  // nothing was integrated

  ImuNoiseDensities negative = someNoise();
  negative.accelerometer_random_walk = -1e-3;
  expectInvalidArgumentNaming([&] { ImuPreintegration(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), negative); },
                              "accelerometer_random_walk");
  ImuNoiseDensities not_finite = someNoise();
  not_finite.gyroscope_noise_density = nan;
  expectInvalidArgumentNaming([&] { ImuPreintegration(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), not_finite); },
                              "gyroscope_noise_density");
  expectInvalidArgumentNaming([&] { ImuPreintegration(Eigen::Vector3d(0, nan, 0), Eigen::Vector3d::Zero(), someNoise()); },
                              "linearisation gyro bias");
  expectInvalidArgumentNaming([&] { pre.predict(ImuState(), Eigen::Vector3d(0, 0, nan)); }, "gravity");
}

}  // namespace
}  // namespace obscal
