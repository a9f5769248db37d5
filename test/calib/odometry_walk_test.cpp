// The odometry increment's covariance under a walk of the global world's alignment about a fixed
// point (odometry_walk.h, docs/derivations.md (D117)), checked against what the walk does to
// RelativePoseCost's residual: world steps drawn from the walk, applied to the later keyframe's
// pose about a point drawn from the estimate's covariance, and the residuals' sample covariance
// compared with the formula.
#include "odometry_walk.h"

#include <array>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "obscal/calib/cost_functions.h"
#include "obscal/core/ceres_manifolds.h"

namespace obscal::detail {
namespace {

Eigen::Vector3d gaussian(std::mt19937& rng, double sigma) {
  std::normal_distribution<double> n(0.0, sigma);
  return {n(rng), n(rng), n(rng)};
}

// e of RelativePoseCost at (T_i, T_j) for the measured increment, unwhitened (identity covariance).
Vector6d incrementResidual(const SE3& measured, const SE3& T_i, const SE3& T_j) {
  const RelativePoseCost cost(measured, Matrix6d::Identity());
  std::array<double, 7> i{}, j{};
  toParameters(T_i, i.data());
  toParameters(T_j, j.data());
  const double* parameters[] = {i.data(), j.data()};
  Vector6d e;
  cost.Evaluate(parameters, e.data(), nullptr);
  return e;
}

TEST(OdometryWalkTest, WorldDriftAboutAPointGivesTheModelledIncrementCovariance) {
  std::mt19937 rng(17);
  const SE3 T_i(SO3::Exp(Eigen::Vector3d(0.4, -1.1, 0.7)), Eigen::Vector3d(1.5, -2.0, 0.7));
  const SE3 T_j = T_i * SE3(SO3::Exp(Eigen::Vector3d(0.02, 0.01, -0.03)), Eigen::Vector3d(0.05, -0.02, 0.01));
  NoiseLevels noise;
  noise.local_rotation_rad_per_sqrt_s = 1e-3;
  noise.local_translation_m_per_sqrt_s = 3e-3;
  // The point as estimated, with its error's covariance; each draw turns about a true point drawn
  // from it.
  Eigen::Matrix3d point_covariance;
  point_covariance << 0.09, 0.02, 0.0, 0.02, 0.04, -0.01, 0.0, -0.01, 0.16;
  noise.world_drift_centre_a = DriftCentre{Eigen::Vector3d(0.4, 1.2, -0.8), point_covariance};
  const Eigen::Matrix3d point_error_root = point_covariance.llt().matrixL();
  const double dt = 0.05;
  const SE3 measured = T_i.inverse() * T_j;

  constexpr int kDraws = 40000;
  Matrix6d sample = Matrix6d::Zero();
  for (int n = 0; n < kDraws; ++n) {
    const SO3 R = SO3::Exp(gaussian(rng, noise.local_rotation_rad_per_sqrt_s * std::sqrt(dt)));
    const Eigen::Vector3d dw = gaussian(rng, noise.local_translation_m_per_sqrt_s * std::sqrt(dt));
    const Eigen::Vector3d c = noise.world_drift_centre_a->position + point_error_root * gaussian(rng, 1.0);
    // The world turns by R about c and shifts by dw: x -> R (x - c) + c + dw.
    const SE3 W(R, c - R.act(c) + dw);
    const Vector6d e = incrementResidual(measured, T_i, W * T_j);
    sample += e * e.transpose() / kDraws;
  }
  const Matrix6d model = odometryWalkCovariance(noise, T_i, dt);
  for (int r = 0; r < 6; ++r) {
    for (int k = 0; k < 6; ++k) {
      // Monte Carlo error of a covariance entry: about sqrt(2 / N) of sqrt(S_rr S_kk), 0.7 %.
      EXPECT_NEAR(sample(r, k), model(r, k), 0.04 * std::sqrt(model(r, r) * model(k, k)))
          << "entry (" << r << ", " << k << ")\nsample\n" << sample << "\nmodel\n" << model;
    }
  }
  // The coupling is what the test is about: the translation variance well above the walk's own.
  EXPECT_GT(model(3, 3) + model(4, 4) + model(5, 5), 1.5 * 3.0 * 9e-6 * dt);
}

TEST(OdometryWalkTest, WalkAboutTheBodyIsIsotropicAndUncoupled) {
  NoiseLevels noise;
  noise.local_rotation_rad_per_sqrt_s = 1e-3;
  noise.local_translation_m_per_sqrt_s = 3e-3;
  const SE3 T_i(SO3::Exp(Eigen::Vector3d(0.4, -1.1, 0.7)), Eigen::Vector3d(1.5, -2.0, 0.7));
  Vector6d variances;
  variances << Eigen::Vector3d::Constant(1e-6 * 0.5 + 1e-12), Eigen::Vector3d::Constant(9e-6 * 0.5 + 1e-12);
  EXPECT_TRUE(odometryWalkCovariance(noise, T_i, 0.5).isApprox(Matrix6d(variances.asDiagonal()), 1e-12));
}

}  // namespace
}  // namespace obscal::detail
