// The IMU preintegration factor (imu_cost_functions.h, docs/derivations.md (D82)-(D85)): zero at the
// true states of exact data, every Jacobian Ceres sees against central differences, the whitened
// residual of noisy data with unit covariance, the gravity tilt block.
#include "obscal/calib/imu_cost_functions.h"

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <ceres/problem.h>
#include <ceres/solver.h>
#include <gtest/gtest.h>

#include "cost_function_jacobians.h"
#include "expect_invalid_argument.h"
#include "imu_test_motion.h"
#include "numerical_jacobian.h"
#include "obscal/core/ceres_manifolds.h"
#include "obscal/stm/imu_kinematics.h"
#include "random_elements.h"

namespace obscal {
namespace {

using test::expectInvalidArgumentNaming;
using test::ceresTangentJacobian;
using test::numericEuclideanJacobian;
using test::numericPoseJacobian;
using test::parametersOf;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Vector15 = Eigen::Matrix<double, 15, 1>;

ImuNoiseDensities someNoise() {
  ImuNoiseDensities n;
  n.gyroscope_noise_density = 1e-3;
  n.gyroscope_random_walk = 1e-4;
  n.accelerometer_noise_density = 1e-2;
  n.accelerometer_random_walk = 1e-3;
  return n;
}

std::shared_ptr<ImuPreintegration> preintegrate(const std::vector<StampedImuSample>& samples,
                                                const Eigen::Vector3d& b_gyro, const Eigen::Vector3d& b_accel,
                                                const ImuNoiseDensities& noise = someNoise()) {
  return std::make_shared<ImuPreintegration>(test::preintegrateSamples(samples, b_gyro, b_accel, noise));
}

// The parameter blocks of one factor, in the cost's order.
struct Blocks {
  std::array<double, 7> T_i{}, T_j{};
  Eigen::Vector3d v_i, v_j;
  Vector6 bias_i, bias_j;
  Eigen::Vector2d tilt;

  Blocks(const ImuState& x_i, const ImuState& x_j, const Eigen::Vector2d& delta)
      : T_i(parametersOf(SE3(x_i.C_ab(), x_i.r_ba_a()))),
        T_j(parametersOf(SE3(x_j.C_ab(), x_j.r_ba_a()))),
        v_i(x_i.v_ba_a()),
        v_j(x_j.v_ba_a()),
        tilt(delta) {
    bias_i << x_i.b_gyro, x_i.b_accel;
    bias_j << x_j.b_gyro, x_j.b_accel;
  }
  std::vector<const double*> pointers() const {
    return {T_i.data(), v_i.data(), bias_i.data(), T_j.data(), v_j.data(), bias_j.data(), tilt.data()};
  }
};

Vector15 residualOf(const ceres::CostFunction& cost, const Blocks& b) {
  Vector15 r;
  cost.Evaluate(b.pointers().data(), r.data(), nullptr);
  return r;
}

const Eigen::Vector3d kGravityReference = Eigen::Vector3d(0.1, -0.2, -1.0).normalized();
const Eigen::Vector2d kTilt(0.03, -0.02);

TEST(ImuCostFunctionsTest, ResidualIsZeroAtTrueStatesWithExactData) {
  const std::vector<StampedImuSample> samples = test::variedImuSamples(0.25, 200.0);
  const ImuState x_i = test::variedImuInitialState();
  const Eigen::Vector3d g_a = gravityFromTilt(kGravityReference, kTilt.data(), kGravityMagnitude);
  const ImuState x_j = propagateImu(x_i, samples, g_a).states.back();
  const ImuPreintegrationCost cost(preintegrate(samples, x_i.b_gyro, x_i.b_accel), kGravityReference);
  const Vector15 r = residualOf(cost, Blocks(x_i, x_j, kTilt));
  EXPECT_LT(r.cwiseAbs().maxCoeff(), 1e-6) << r.transpose();
  // The residual is not blind: another tilt or bias shows, the bias one whitened by rw sqrt(T).
  EXPECT_GT(residualOf(cost, Blocks(x_i, x_j, kTilt + Eigen::Vector2d(1e-2, 0))).norm(), 2.0);
  ImuState x_j_biased = x_j;
  x_j_biased.b_accel.x() += 1e-3;
  EXPECT_NEAR(residualOf(cost, Blocks(x_i, x_j_biased, kTilt))(12), 1e-3 / (1e-3 * std::sqrt(0.25)), 1e-9);
}

// With linearisation biases off the states' biases, perturbed states and a large tilt, so that every
// term of every Jacobian is exercised (D85).
TEST(ImuCostFunctionsTest, JacobiansOfAllBlocksMatchCentralDifferences) {
  std::mt19937 rng(85);
  const std::vector<StampedImuSample> samples = test::variedImuSamples(0.2, 200.0);
  for (int trial = 0; trial < 4; ++trial) {
    ImuState x_i = test::variedImuInitialState();
    x_i.X_ab = x_i.X_ab.plus(test::randomVector(rng, 9, 1.0));
    const Eigen::Vector3d g_a = gravityFromTilt(kGravityReference, kTilt.data(), kGravityMagnitude);
    ImuState x_j = propagateImu(x_i, samples, g_a).states.back();
    // Residual far from zero: the increment of different data, moved states and biases.
    x_j.X_ab = x_j.X_ab.plus(test::randomVector(rng, 9, 0.3));
    x_j.b_gyro += test::randomVector(rng, 3, 0.01);
    x_j.b_accel += test::randomVector(rng, 3, 0.1);
    const auto pre = preintegrate(samples, x_i.b_gyro + test::randomVector(rng, 3, 0.02),
                                  x_i.b_accel + test::randomVector(rng, 3, 0.2));
    const ImuPreintegrationCost cost(pre, kGravityReference, 9.81);
    const Eigen::Vector2d tilt = trial == 0 ? Eigen::Vector2d::Zero() : Eigen::Vector2d(test::randomVector(rng, 2, 0.5));
    const Blocks b(x_i, x_j, tilt);
    const std::vector<const double*> blocks = b.pointers();
    ASSERT_GT(residualOf(cost, b).head<9>().norm(), 10.0);
    EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(cost, blocks, 0, true), numericPoseJacobian(cost, blocks, 0), 1e-6);
    EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(cost, blocks, 1, false), numericEuclideanJacobian<3>(cost, blocks, 1), 1e-6);
    EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(cost, blocks, 2, false), numericEuclideanJacobian<6>(cost, blocks, 2), 1e-6);
    EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(cost, blocks, 3, true), numericPoseJacobian(cost, blocks, 3), 1e-6);
    EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(cost, blocks, 4, false), numericEuclideanJacobian<3>(cost, blocks, 4), 1e-6);
    EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(cost, blocks, 5, false), numericEuclideanJacobian<6>(cost, blocks, 5), 1e-6);
    EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(cost, blocks, 6, false), numericEuclideanJacobian<2>(cost, blocks, 6), 1e-6);
  }
}

// Noisy samples, true states: the first 9 whitened residuals have unit covariance (mean square 9 within
// the chi-square band of 9 x 400 degrees of freedom, 3.3 sigma).
TEST(ImuCostFunctionsTest, WhitenedResidualOfNoisyDataHasUnitCovariance) {
  const std::vector<StampedImuSample> samples = test::variedImuSamples(0.2, 200.0);
  const ImuState x_i = test::variedImuInitialState();
  const Eigen::Vector3d g_a = gravityFromTilt(kGravityReference, kTilt.data(), kGravityMagnitude);
  const ImuState x_j = propagateImu(x_i, samples, g_a).states.back();
  const Blocks truth(x_i, x_j, kTilt);
  const ImuNoiseDensities noise = someNoise();
  constexpr int kRuns = 400;
  std::mt19937 rng(12);
  double sum = 0.0;
  for (int run = 0; run < kRuns; ++run) {
    const std::vector<StampedImuSample> noisy = test::withWhiteImuNoise(samples, noise, rng);
    const ImuPreintegrationCost cost(preintegrate(noisy, x_i.b_gyro, x_i.b_accel, noise), kGravityReference);
    sum += residualOf(cost, truth).head<9>().squaredNorm();
  }
  EXPECT_NEAR(sum / kRuns, 9.0, 3.3 * std::sqrt(2.0 * 9.0 / kRuns));
}

// The factor in a solve, as the calibrator uses it: keyframe i and gravity held, keyframe j (pose on
// Se3Manifold, velocity, biases) started far off is recovered from exact data.
TEST(ImuCostFunctionsTest, CeresRecoversTheNextKeyframeFromAPerturbedStart) {
  const std::vector<StampedImuSample> samples = test::variedImuSamples(0.25, 200.0);
  const ImuState x_i = test::variedImuInitialState();
  const Eigen::Vector3d g_a = gravityFromTilt(kGravityReference, kTilt.data(), kGravityMagnitude);
  const ImuState x_j = propagateImu(x_i, samples, g_a).states.back();
  ImuState start = x_j;
  start.X_ab = x_j.X_ab.plus((SE23::Tangent() << 0.3, -0.2, 0.25, 0.5, -0.4, 0.3, 0.4, 0.3, -0.5).finished());
  start.b_gyro += Eigen::Vector3d(0.01, -0.01, 0.02);
  start.b_accel += Eigen::Vector3d(-0.1, 0.2, 0.1);
  const Blocks truth(x_i, x_j, kTilt);
  Blocks b(x_i, start, kTilt);

  ceres::Problem problem;
  problem.AddResidualBlock(new ImuPreintegrationCost(preintegrate(samples, x_i.b_gyro, x_i.b_accel), kGravityReference),
                           nullptr, b.T_i.data(), b.v_i.data(), b.bias_i.data(), b.T_j.data(), b.v_j.data(),
                           b.bias_j.data(), b.tilt.data());
  problem.SetManifold(b.T_i.data(), new Se3Manifold);
  problem.SetManifold(b.T_j.data(), new Se3Manifold);
  for (double* held : {b.T_i.data(), b.v_i.data(), b.bias_i.data(), b.tilt.data()}) problem.SetParameterBlockConstant(held);
  ceres::Solver::Options options;
  options.function_tolerance = 1e-16;
  options.gradient_tolerance = 1e-16;
  options.parameter_tolerance = 1e-14;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  ASSERT_TRUE(summary.IsSolutionUsable()) << summary.BriefReport();
  const SE3 T_j = se3FromParameters(b.T_j.data());
  EXPECT_LT(T_j.minus(se3FromParameters(truth.T_j.data())).norm(), 1e-9) << summary.BriefReport();
  EXPECT_LT((b.v_j - truth.v_j).norm(), 1e-9);
  EXPECT_LT((b.bias_j - truth.bias_j).norm(), 1e-9);
}

TEST(ImuCostFunctionsTest, GravityFromTiltIsTheReferenceRotatedAboutItsTiltAxes) {
  std::mt19937 rng(3);
  for (const Eigen::Vector3d& g_ref : {Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(1, 0, 0),
                                      Eigen::Vector3d(test::randomUnitVector(rng))}) {
    const Eigen::Matrix<double, 3, 2> B = gravityTiltBasis(g_ref);
    EXPECT_LT((B.transpose() * B - Eigen::Matrix2d::Identity()).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LT((B.transpose() * g_ref).cwiseAbs().maxCoeff(), 1e-15);
    const Eigen::Vector2d zero = Eigen::Vector2d::Zero();
    EXPECT_LT((gravityFromTilt(g_ref, zero.data(), 9.8) - 9.8 * g_ref).norm(), 1e-15);
    for (const Eigen::Vector2d& delta : {Eigen::Vector2d(0, 0), Eigen::Vector2d(0.3, -0.4), Eigen::Vector2d(1.2, 0.9)}) {
      Eigen::Matrix<double, 3, 2> J;
      const Eigen::Vector3d g = gravityFromTilt(g_ref, delta.data(), 9.8, &J);
      EXPECT_NEAR(g.norm(), 9.8, 1e-12);
      const Eigen::MatrixXd numeric = test::centralDifferenceJacobian(
          [&](const Eigen::Vector2d& d) { return gravityFromTilt(g_ref, d.data(), 9.8); }, delta);
      EXPECT_JACOBIAN_NEAR(J, numeric, 1e-8);
    }
  }
  // A small tilt about e1 turns gravity towards -e2 (right-handed about e1): Exp(t e1) g_ref = g_ref + t e1 x g_ref.
  const Eigen::Vector3d g_ref(0, 0, -1);
  const Eigen::Vector2d small(1e-6, 0.0);
  const Eigen::Vector3d e1 = gravityTiltBasis(g_ref).col(0);
  EXPECT_LT((gravityFromTilt(g_ref, small.data(), 1.0) - (g_ref + 1e-6 * e1.cross(g_ref))).norm(), 1e-12);
}

TEST(ImuCostFunctionsTest, InvalidConstructionThrowsNamingTheValue) {
  const std::vector<StampedImuSample> samples = test::variedImuSamples(0.1, 200.0);
  const Eigen::Vector3d b = Eigen::Vector3d::Zero();
  const auto pre = preintegrate(samples, b, b);
  expectInvalidArgumentNaming([&] { ImuPreintegrationCost(pre, Eigen::Vector3d(0, 0, -9.8)); }, "unit norm");
  expectInvalidArgumentNaming([&] { ImuPreintegrationCost(pre, Eigen::Vector3d(0, 0, -1), -9.8); }, "gravity_magnitude");
  expectInvalidArgumentNaming([&] { ImuPreintegrationCost(nullptr, Eigen::Vector3d(0, 0, -1)); }, "null");
  ImuNoiseDensities no_walk = someNoise();
  no_walk.gyroscope_random_walk = 0.0;
  expectInvalidArgumentNaming([&] { ImuPreintegrationCost(preintegrate(samples, b, b, no_walk), Eigen::Vector3d(0, 0, -1)); },
                              "gyroscope_random_walk");
  // One sample excites 6 of the 9 directions: the covariance is singular.
  const std::vector<StampedImuSample> one(samples.begin(), samples.begin() + 2);
  expectInvalidArgumentNaming([&] { ImuPreintegrationCost(preintegrate(one, b, b), Eigen::Vector3d(0, 0, -1)); },
                              "singular");
  expectInvalidArgumentNaming(
      [&] { ImuPreintegrationCost(std::make_shared<ImuPreintegration>(b, b, someNoise()), Eigen::Vector3d(0, 0, -1)); },
      "duration_s");
  // A diverged trial point is refused, not thrown.
  const ImuPreintegrationCost cost(pre, Eigen::Vector3d(0, 0, -1));
  Blocks nan_blocks(ImuState(), ImuState(), Eigen::Vector2d::Zero());
  nan_blocks.v_j(1) = std::nan("");
  Vector15 r;
  EXPECT_FALSE(cost.Evaluate(nan_blocks.pointers().data(), r.data(), nullptr));
  const Eigen::Vector2d nan_tilt(std::nan(""), 0.0);
  expectInvalidArgumentNaming([&] { gravityFromTilt(Eigen::Vector3d(0, 0, -1), nan_tilt.data(), 9.8); }, "tilt");
}

}  // namespace
}  // namespace obscal
