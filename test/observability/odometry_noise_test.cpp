// Odometry noise in configurations A and B (pose_sensor_systems.h, docs/derivations.md (D76)): the
// increment Jacobians against finite differences, the exact system as the limit of vanishing noise,
// and the structural nullspace of every Table 1 row unchanged by the noise.
#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "nullspace_expectations.h"
#include "numerical_jacobian.h"
#include "obscal/core/errors.h"
#include "obscal/core/schur_complement.h"
#include "obscal/models/global_pose.h"
#include "obscal/models/relative_pose.h"
#include "obscal/observability/observability_analysis.h"
#include "obscal/observability/pose_sensor_systems.h"
#include "random_elements.h"
#include "table1_cases.h"

namespace obscal::test {
namespace {

constexpr double kDuration = 10.0;
constexpr int kSamples = 101;

// The calibrator's default random walk (CalibratorOptions): 1 mrad and 2 mm per sqrt(s).
const OdometryNoise kCalibratorDefaultOdometry{1e-3, 2e-3};

// The position-additive pose perturbation of the header: (Exp(dphi) C, r + dr).
SE3 perturbAdditive(const SE3& T, const Vector6d& eps) {
  return SE3(SO3::Exp(eps.head<3>()) * T.rotation(), T.translation() + eps.tail<3>());
}

TEST(OdometryNoiseTest, IncrementJacobiansMatchFiniteDifferences) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 5; ++trial) {
    const SE3 T_k(SO3::Exp(randomVector(rng, 3, 1.0)), randomVector(rng, 3, 30.0));
    const SE3 T_k1 = T_k * SE3(SO3::Exp(randomVector(rng, 3, 0.3)), randomVector(rng, 3, 2.0));
    const SE3 measured = T_k.inverse() * T_k1;
    const IncrementJacobians J = odometryIncrementJacobians(T_k, T_k1);
    const auto e_of_k = [&](const Vector6d& eps) {
      return Vector6d(relativePoseError(measured, predictRelativePose(perturbAdditive(T_k, eps), T_k1)));
    };
    const auto e_of_k1 = [&](const Vector6d& eps) {
      return Vector6d(relativePoseError(measured, predictRelativePose(T_k, perturbAdditive(T_k1, eps))));
    };
    EXPECT_JACOBIAN_NEAR(J.J_e_eps_k, centralDifferenceJacobian(e_of_k, Vector6d(Vector6d::Zero())), 1e-7);
    EXPECT_JACOBIAN_NEAR(J.J_e_eps_k1, centralDifferenceJacobian(e_of_k1, Vector6d(Vector6d::Zero())), 1e-7);
  }
}

TEST(OdometryNoiseTest, NoiseMustBeBothZeroOrBothPositive) {
  const auto window = table1Cases(Table1Nominal()).front().motion.sample(kDuration, kSamples);
  EXPECT_THROW(buildGlobalPoseSystem(window, SE3(), 0.0, GlobalPoseNoise(), OdometryNoise{1e-3, 0.0}),
               InvalidArgument);
  EXPECT_THROW(buildGlobalPositionSystem(window, Eigen::Vector3d::Zero(), 0.0, 0.01, OdometryNoise{-1e-3, 1e-3}),
               InvalidArgument);
  EXPECT_THROW(buildGlobalPoseSystem(window, SE3(), 0.0, GlobalPoseNoise(), OdometryNoise{NAN, 1e-3}), InvalidArgument);
  // Zero is the exact system, bit for bit.
  const ObservabilitySystem exact = buildGlobalPoseSystem(window, SE3(), 0.0, GlobalPoseNoise());
  const ObservabilitySystem zero = buildGlobalPoseSystem(window, SE3(), 0.0, GlobalPoseNoise(), OdometryNoise{});
  EXPECT_EQ(exact.matrix, zero.matrix);
  EXPECT_EQ(exact.row_sigma, zero.row_sigma);
}

// The marginal covariance of the calibration in physical units, all of it (the analysis' blocks).
Eigen::VectorXd standardDeviations(const ObservabilityAnalysis& analysis) {
  Eigen::VectorXd sd(0);
  for (const CalibrationBlockReport& b : analysis.blocks) {
    Eigen::VectorXd joined(sd.size() + b.standard_deviation.size());
    joined << sd, b.standard_deviation;
    sd = joined;
  }
  return sd;
}

// General motion (the Table 1 "general" row): as the random walk vanishes, the information
// converges to the exact system's; with the calibrator's levels it can only be smaller.
TEST(OdometryNoiseTest, VanishingNoiseGivesTheExactSystemAndNoiseOnlyRemovesInformation) {
  const Table1Nominal nominal;
  for (const Table1Case& c : table1Cases(nominal)) {
    if (c.name != "General") continue;
    const auto window = c.motion.sample(kDuration, kSamples);
    for (const bool position : {false, true}) {
      SCOPED_TRACE(position ? "B" : "A");
      const auto build = [&](const OdometryNoise& odometry) {
        return position ? buildGlobalPositionSystem(window, nominal.T_bc.translation(), 0.0, 0.01, odometry)
                        : buildGlobalPoseSystem(window, nominal.T_bc, 0.0, GlobalPoseNoise(), odometry);
      };
      const ParameterTolerances tolerances;
      const ObservabilityAnalysis exact = analyseObservability(build(OdometryNoise{}), tolerances);
      const ObservabilitySystem tiny_system = build(OdometryNoise{1e-9, 1e-9});
      EXPECT_LE(tiny_system.matrix.rows(), tiny_system.matrix.cols());
      EXPECT_EQ(tiny_system.matrix.cols(), position ? 10 : 13);
      const ObservabilityAnalysis tiny = analyseObservability(tiny_system, tolerances);
      const ObservabilityAnalysis noisy = analyseObservability(build(kCalibratorDefaultOdometry), tolerances);
      const Eigen::VectorXd sd_exact = standardDeviations(exact);
      const Eigen::VectorXd sd_tiny = standardDeviations(tiny);
      const Eigen::VectorXd sd_noisy = standardDeviations(noisy);
      ASSERT_TRUE(sd_exact.allFinite());
      for (Eigen::Index i = 0; i < sd_exact.size(); ++i) {
        EXPECT_NEAR(sd_tiny(i), sd_exact(i), 1e-4 * sd_exact(i)) << "axis " << i;
        EXPECT_GT(sd_noisy(i), sd_exact(i)) << "axis " << i;
      }
      // The whole information, eps_0 included: exact minus noisy is positive semi-definite.
      const auto information = [&](const ObservabilitySystem& s) {
        const Eigen::MatrixXd W = s.row_sigma.cwiseInverse().asDiagonal() * s.matrix;
        return Eigen::MatrixXd(W.transpose() * W);
      };
      const Eigen::MatrixXd F_exact = information(build(OdometryNoise{}));
      const Eigen::MatrixXd F_noisy = information(build(kCalibratorDefaultOdometry));
      const Eigen::VectorXd loss = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(F_exact - F_noisy).eigenvalues();
      EXPECT_GT(loss.minCoeff(), -1e-9 * F_exact.norm());
    }
  }
}

// The same information built the calibrator's way, without the reduction: one split-perturbed pose
// per sample (SE3::plus), RelativePoseCost's rows (predictRelativePose, relativePoseError, D26) and the
// global rows, dense; with odometry.scale_estimated also the scale (a, b) of the measured translation
// (D33), its rows by central differences of relativePoseError in a and b, under the calibrator's
// prior (OdometryScalePrior); then the Schur complement of every pose but the first and of the
// scale. The reduced system must have this Gram matrix.
Eigen::MatrixXd fullChainInformation(const std::vector<MotionSample>& window, const SE3& T_bc,
                                     const GlobalPoseNoise& noise, const OdometryNoise& odometry) {
  const Eigen::Index n = static_cast<Eigen::Index>(window.size());
  const Eigen::Index ns = odometry.scale_estimated ? 2 : 0;
  const Eigen::Index cols = 6 * n + 7 + ns;
  const Eigen::Index scale_col = 6 * n + 7;
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(6 * n + 6 * (n - 1) + ns, cols);
  const Eigen::Vector3d origin = window.front().T_ab.translation();
  const auto pose = [&](Eigen::Index k) {
    return SE3(window[static_cast<std::size_t>(k)].T_ab.rotation(), window[static_cast<std::size_t>(k)].T_ab.translation() - origin);
  };
  Vector6d w_global;
  w_global << Eigen::Vector3d::Constant(1.0 / noise.rotation_rad), Eigen::Vector3d::Constant(1.0 / noise.position_m);
  for (Eigen::Index k = 0; k < n; ++k) {
    GlobalPoseJacobians G;
    predictGlobalPose(pose(k), window[static_cast<std::size_t>(k)].twist, 0.0, T_bc, &G);
    J.block<6, 6>(6 * k, 6 * k) = w_global.asDiagonal() * G.J_y_T_ab;
    J.block<6, 6>(6 * k, 6 * n) = w_global.asDiagonal() * G.J_y_T_bc;
    J.block<6, 1>(6 * k, 6 * n + 6) = w_global.asDiagonal() * G.J_y_dt;
  }
  for (Eigen::Index k = 0; k + 1 < n; ++k) {
    const double dt = toSeconds(window[static_cast<std::size_t>(k + 1)].t_ns - window[static_cast<std::size_t>(k)].t_ns);
    Vector6d w;
    w << Eigen::Vector3d::Constant(1.0 / (odometry.rotation_rad_per_sqrt_s * std::sqrt(dt))),
        Eigen::Vector3d::Constant(1.0 / (odometry.translation_m_per_sqrt_s * std::sqrt(dt)));
    RelativePoseJacobians R;
    const SE3 predicted = predictRelativePose(pose(k), pose(k + 1), &R);
    Matrix6d J_e_pred;
    relativePoseError(predicted, predicted, &J_e_pred);
    const Eigen::Index row = 6 * n + 6 * k;
    J.block<6, 6>(row, 6 * k) = w.asDiagonal() * J_e_pred * R.J_y_T_i;
    J.block<6, 6>(row, 6 * (k + 1)) = w.asDiagonal() * J_e_pred * R.J_y_T_j;
    if (ns > 0) {
      const double tau_min = toSeconds((window[static_cast<std::size_t>(k)].t_ns + window[static_cast<std::size_t>(k + 1)].t_ns) / 2 -
                                       window.front().t_ns) / 60.0;
      const auto error = [&](double a, double b) {
        const SE3 measured(predicted.rotation(), (1.0 + a + b * tau_min) * predicted.translation());
        return relativePoseError(measured, predicted);
      };
      const double h = 1e-6;
      J.block<6, 1>(row, scale_col) = w.asDiagonal() * (error(h, 0.0) - error(-h, 0.0)) / (2.0 * h);
      J.block<6, 1>(row, scale_col + 1) = w.asDiagonal() * (error(0.0, h) - error(0.0, -h)) / (2.0 * h);
    }
  }
  if (ns > 0) {
    J(J.rows() - 2, scale_col) = 1.0 / OdometryScalePrior::kErrorSigma;
    J(J.rows() - 1, scale_col + 1) = 1.0 / OdometryScalePrior::kDriftSigmaPerMin;
  }
  // Keep the first pose and the calibration: move them to the end, eliminate the rest.
  Eigen::MatrixXd ordered(J.rows(), cols);
  ordered << J.middleCols(6, 6 * (n - 1)), J.rightCols(ns), J.leftCols(6), J.middleCols(6 * n, 7);
  const Eigen::MatrixXd H = ordered.transpose() * ordered;
  return schurComplement(H, Eigen::VectorXd::Zero(cols), static_cast<int>(6 * (n - 1) + ns)).information;
}

TEST(OdometryNoiseTest, ReducedSystemHasTheFullChainsMarginalInformation) {
  const Table1Nominal nominal;
  for (const Table1Case& c : table1Cases(nominal)) {
    if (c.name != "General" && c.name != "OneAxisRotation") continue;
    for (const bool scale : {false, true}) {
      SCOPED_TRACE(c.name + (scale ? ", scale estimated" : ", scale known"));
      OdometryNoise odometry = kCalibratorDefaultOdometry;
      odometry.scale_estimated = scale;
      const auto window = c.motion.sample(kDuration, 41);
      const ObservabilitySystem reduced = buildGlobalPoseSystem(window, nominal.T_bc, 0.0, GlobalPoseNoise(), odometry);
      const Eigen::MatrixXd F_reduced = reduced.matrix.transpose() * reduced.matrix;
      const Eigen::MatrixXd F_full = fullChainInformation(window, nominal.T_bc, GlobalPoseNoise(), odometry);
      EXPECT_LT((F_reduced - F_full).norm(), 1e-8 * F_full.norm()) << "reduced\n" << F_reduced << "\nfull\n" << F_full;
    }
  }
}

// An unknown scale only removes information: the marginal information with it is below the one
// without it (their difference positive semi-definite, and not zero).
TEST(OdometryNoiseTest, AnUnknownScaleOnlyRemovesInformation) {
  const Table1Nominal nominal;
  for (const Table1Case& c : table1Cases(nominal)) {
    if (c.name != "General") continue;
    const auto window = c.motion.sample(kDuration, 41);
    OdometryNoise scaled = kCalibratorDefaultOdometry;
    scaled.scale_estimated = true;
    const Eigen::MatrixXd A = buildGlobalPoseSystem(window, nominal.T_bc, 0.0, GlobalPoseNoise(), kCalibratorDefaultOdometry).matrix;
    const Eigen::MatrixXd B = buildGlobalPoseSystem(window, nominal.T_bc, 0.0, GlobalPoseNoise(), scaled).matrix;
    const Eigen::MatrixXd difference = A.transpose() * A - B.transpose() * B;
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(difference);
    EXPECT_GT(eig.eigenvalues().minCoeff(), -1e-9 * eig.eigenvalues().cwiseAbs().maxCoeff());
    EXPECT_GT(eig.eigenvalues().maxCoeff(), 1e-6 * (A.transpose() * A).norm());
  }
}

class OdometryNoiseTable1Test : public ::testing::TestWithParam<std::size_t> {
 protected:
  Table1Nominal nominal_;
  Table1Case case_ = table1Cases(nominal_).at(GetParam());
};

// The structural nullspace with the calibrator's odometry noise is the exact system's: the analytic
// null vectors of every satisfied constraint span it, and each block has the same unobservable
// directions.
void expectSameStructure(const ObservabilityAnalysis& exact, const ObservabilityAnalysis& noisy,
                         const std::vector<Eigen::VectorXd>& expected) {
  EXPECT_EQ(noisy.nullity, exact.nullity) << "normalised singular values: "
                                          << noisy.normalized_singular_values.transpose();
  EXPECT_EQ(noisy.nullity, spanDimension(expected, noisy.column_scale));
  for (std::size_t j = 0; j < expected.size(); ++j) {
    EXPECT_LT(distanceFromNullspace(noisy, expected[j]), 1e-7) << "expected vector " << j;
  }
  ASSERT_EQ(noisy.blocks.size(), exact.blocks.size());
  for (std::size_t b = 0; b < exact.blocks.size(); ++b) {
    const CalibrationBlockReport& e = exact.blocks[b];
    const CalibrationBlockReport& n = noisy.blocks[b];
    SCOPED_TRACE(calibrationBlockName(e.block));
    ASSERT_EQ(n.unobservable_directions.size(), e.unobservable_directions.size());
    for (Eigen::Index i = 0; i < e.standard_deviation.size(); ++i) {
      EXPECT_EQ(std::isinf(n.standard_deviation(i)), std::isinf(e.standard_deviation(i))) << "axis " << i;
    }
    if (e.unobservable_directions.empty()) continue;
    Eigen::MatrixXd E(e.standard_deviation.size(), static_cast<Eigen::Index>(e.unobservable_directions.size()));
    for (std::size_t j = 0; j < e.unobservable_directions.size(); ++j) {
      E.col(static_cast<Eigen::Index>(j)) = e.unobservable_directions[j];
    }
    for (const Eigen::VectorXd& d : n.unobservable_directions) {
      EXPECT_LT((d - E * (E.transpose() * d)).norm(), 1e-6) << "direction " << d.transpose();
    }
  }
}

TEST_P(OdometryNoiseTable1Test, GlobalPoseKeepsTheStructuralNullspace) {
  const auto window = case_.motion.sample(kDuration, kSamples);
  const ParameterTolerances tolerances;
  const ObservabilityAnalysis exact =
      analyseObservability(buildGlobalPoseSystem(window, nominal_.T_bc, 0.0, GlobalPoseNoise()), tolerances);
  const ObservabilityAnalysis noisy = analyseObservability(
      buildGlobalPoseSystem(window, nominal_.T_bc, 0.0, GlobalPoseNoise(), kCalibratorDefaultOdometry), tolerances);
  std::vector<Eigen::VectorXd> expected;
  for (const NullVector& v : case_.expected) expected.push_back(v.n);
  expectSameStructure(exact, noisy, expected);
}

TEST_P(OdometryNoiseTable1Test, GlobalPositionKeepsTheStructuralNullspace) {
  const auto window = case_.motion.sample(kDuration, kSamples);
  const Eigen::Vector3d r_cb_b = nominal_.T_bc.translation();
  const ParameterTolerances tolerances;
  const ObservabilityAnalysis exact =
      analyseObservability(buildGlobalPositionSystem(window, r_cb_b, 0.0, 0.01), tolerances);
  const ObservabilityAnalysis noisy = analyseObservability(
      buildGlobalPositionSystem(window, r_cb_b, 0.0, 0.01, kCalibratorDefaultOdometry), tolerances);
  std::vector<Eigen::VectorXd> expected;
  for (const NullVector& v : case_.expected) expected.push_back(toPositionConfiguration(v.n, r_cb_b));
  expectSameStructure(exact, noisy, expected);
}

std::string rowName(const ::testing::TestParamInfo<std::size_t>& row) { return table1Cases(Table1Nominal()).at(row.param).name; }

INSTANTIATE_TEST_SUITE_P(Rows, OdometryNoiseTable1Test,
                         ::testing::Range<std::size_t>(0, table1Cases(Table1Nominal()).size()), rowName);

}  // namespace
}  // namespace obscal::test
