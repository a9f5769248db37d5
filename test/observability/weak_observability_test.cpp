// Near-degenerate motion with noise: nearly planar driving (a 1 deg wobble about a second axis) makes
// the vertical lever arm weakly observable, not unobservable. The standard deviation the analysis
// predicts must match the spread of a small Gauss-Newton calibration over 200 noisy simulations.
#include <cmath>
#include <random>

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include "analytic_motions.h"
#include "obscal/models/global_pose.h"
#include "obscal/observability/observability_analysis.h"
#include "obscal/observability/pose_sensor_systems.h"

namespace obscal::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

AnalyticMotion nearlyPlanar() {
  AnalyticMotion m{oneAxisRotation(SO3::Identity(), Eigen::Vector3d::UnitZ(), 0.3, 0.4),
                   wavyTranslation(Eigen::Vector3d(1.0, 2.0, 0.5), Eigen::Vector3d(1.0, 1.0, 0.0))};
  const auto planar = m.rotation;
  const double wobble = 1.0 * kPi / 180.0;
  m.rotation = [planar, wobble](double t) {
    RotationState s = planar(t);
    const Eigen::Vector3d phi = wobble * std::sin(1.7 * t) * Eigen::Vector3d::UnitX();
    s.C_ab = s.C_ab * SO3::Exp(phi);
    s.omega_ba_b = SO3::Exp(-phi).matrix() * s.omega_ba_b + wobble * 1.7 * std::cos(1.7 * t) * Eigen::Vector3d::UnitX();
    return s;
  };
  return m;
}

struct Estimate {
  SE3 dT;  // left correction of every body pose (the pose error at the window start)
  SE3 T_bc;
  double tau = 0.0;
};

// Gauss-Newton on the global pose residuals (globalPoseError) over the 13 parameters.
Estimate calibrate(const std::vector<MotionSample>& window, const std::vector<SE3>& measured, Estimate x,
                   const GlobalPoseNoise& noise) {
  for (int iteration = 0; iteration < 4; ++iteration) {
    Eigen::Matrix<double, 13, 13> H = Eigen::Matrix<double, 13, 13>::Zero();
    Eigen::Matrix<double, 13, 1> g = Eigen::Matrix<double, 13, 1>::Zero();
    for (std::size_t k = 0; k < window.size(); ++k) {
      GlobalPoseJacobians J;
      const SE3 predicted = predictGlobalPose(x.dT * window[k].T_ab, window[k].twist, x.tau, x.T_bc, &J);
      Matrix6d J_e_pred;
      Vector6d e = globalPoseError(measured[k], predicted, &J_e_pred);
      Eigen::Matrix<double, 6, 13> A;
      A << J_e_pred * J.J_y_T_ab, J_e_pred * J.J_y_T_bc, J_e_pred * J.J_y_dt;
      Vector6d w;
      w << Eigen::Vector3d::Constant(1.0 / noise.rotation_rad), Eigen::Vector3d::Constant(1.0 / noise.position_m);
      A = w.asDiagonal() * A;
      e = w.asDiagonal() * e;
      H += A.transpose() * A;
      g += A.transpose() * e;
    }
    const Eigen::Matrix<double, 13, 1> step = -H.ldlt().solve(g);
    x.dT = x.dT.plus(step.segment<6>(0));
    x.T_bc = x.T_bc.plus(step.segment<6>(6));
    x.tau += step(12);
  }
  return x;
}

TEST(WeakObservabilityTest, PredictedStandardDeviationMatchesMonteCarlo) {
  const std::vector<MotionSample> window = nearlyPlanar().sample(10.0, 101);
  const SE3 T_bc(SO3::Exp(Eigen::Vector3d(0.1, -0.2, 0.3)), Eigen::Vector3d(0.3, -0.2, 0.15));
  const double tau = 0.01;
  GlobalPoseNoise noise;
  noise.rotation_rad = 0.5 * kPi / 180.0;
  noise.position_m = 0.01;

  const ObservabilityAnalysis analysis =
      analyseObservability(buildGlobalPoseSystem(window, T_bc, tau, noise), ParameterTolerances());
  const CalibrationBlockReport* t = analysis.findBlock(CalibrationBlock::kExtrinsicTranslation);
  ASSERT_EQ(analysis.nullity, 0);
  EXPECT_EQ(t->verdict, Verdict::kWeaklyObservable);
  ASSERT_EQ(t->weak_directions.size(), 1u);
  EXPECT_NEAR(t->weak_directions[0].direction.z(), 1.0, 0.05);
  const double predicted_z = t->standard_deviation(2);
  EXPECT_GT(predicted_z, ParameterTolerances().translation_m);

  std::mt19937 rng(20240917);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<SE3> truth_measurements;
  for (const MotionSample& s : window) truth_measurements.push_back(predictGlobalPose(s.T_ab, s.twist, tau, T_bc));
  constexpr int kRuns = 200;
  double sum = 0.0, sum_sq = 0.0;
  for (int run = 0; run < kRuns; ++run) {
    std::vector<SE3> measured;
    // Noise as globalPoseError defines it: rotation left, position additive.
    for (const SE3& y : truth_measurements) {
      const Eigen::Vector3d n_phi(normal(rng), normal(rng), normal(rng));
      const Eigen::Vector3d n_r(normal(rng), normal(rng), normal(rng));
      measured.push_back(SE3(y.rotation().plus(noise.rotation_rad * n_phi), y.translation() + noise.position_m * n_r));
    }
    const Estimate estimate = calibrate(window, measured, Estimate{SE3(), T_bc, tau}, noise);
    const double error_z = estimate.T_bc.translation().z() - T_bc.translation().z();
    sum += error_z;
    sum_sq += error_z * error_z;
  }
  const double mean = sum / kRuns;
  const double spread = std::sqrt(sum_sq / kRuns - mean * mean);
  // 200 runs estimate a standard deviation to about 5 % (1/sqrt(2 * 200)); allow three of those.
  EXPECT_NEAR(spread / predicted_z, 1.0, 0.15) << "predicted " << predicted_z << " m, Monte Carlo " << spread << " m";
}

}  // namespace
}  // namespace obscal::test
