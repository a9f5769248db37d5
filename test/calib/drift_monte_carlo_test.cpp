// The drift cases of issue 10 (drift_cases.h) in a few Monte Carlo runs each: the calibrator's RMSE
// per axis group against the Cramer-Rao bound of the true noise and drift (drift_bound.h) and the
// mean NEES of its reported covariance. calib_bench --section drift runs the same with 100 runs.
//
// Tolerances from the run count: with N runs the squared error of a group of d axes summed over
// the runs is, for an efficient unbiased estimator, chi-square with d N degrees of freedom (times
// the bound), so RMSE / CRB stays below sqrt(chi2_{dN}(0.995) / (dN)) with 99.5 % probability; the
// aim (1.2 x the bound) is asserted with that factor on top. The mean NEES over N runs is
// chi2_{7N} / N for an honest covariance: asserted inside its two-sided 99 % band.
//
// The aim is missed today in every case, for reasons in the estimator's noise model
// (docs/calibrator.md, "Drift robustness"): the tests are disabled, with the numbers of
// calib_bench's 100 runs (RMSE / CRB of the groups rotation / translation / time offset, mean NEES
// for 7 dof against the 95 % band of the mean, [6.29, 7.75]). Run them with
// --gtest_also_run_disabled_tests once the estimator models the drift.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "drift_bound.h"

namespace obscal::test {
namespace {

constexpr int kRuns = 8;
constexpr double kDurationS = 60.0;
constexpr double kAim = 1.2;
constexpr double kZ995 = 2.5758293035489004;

// Wilson-Hilferty quantile of chi-square(dof) at the standard-normal quantile z.
double chiSquareQuantile(double dof, double z) {
  const double a = 2.0 / (9.0 * dof);
  return dof * std::pow(1.0 - a + z * std::sqrt(a), 3);
}

struct Group {
  const char* name;
  int offset;
  int size;
};
constexpr Group kRotation{"rotation", 0, 3}, kTranslation{"translation", 3, 3}, kTimeOffset{"time offset", 6, 1};

struct MonteCarlo {
  Matrix7d bound;
  std::vector<Eigen::Matrix<double, 7, 1>> errors;
  double mean_nees = 0.0;
};

MonteCarlo runMonteCarlo(const DriftCase& d) {
  MonteCarlo mc;
  const simulation::SimulatedData first = simulateDriftRun(d, 1);
  mc.bound = driftCramerRaoBound(d, first.motion, first.global_poses);
  for (int r = 0; r < kRuns; ++r) {
    const simulation::SimulatedData data = simulateDriftRun(d, static_cast<std::uint32_t>(1 + r));
    Calibrator calibrator(driftRunOptions());
    feed(calibrator, d.base, data);
    const CalibrationEstimate e = calibrator.estimate();
    EXPECT_TRUE(e.valid) << "run " << r << ": " << e.status;
    if (!e.valid) continue;
    Eigen::Matrix<double, 7, 1> error;
    error << (e.T_bc.rotation() * d.base.T_bc.rotation().inverse()).Log(), e.T_bc.translation() - d.base.T_bc.translation(),
        e.tau_bc_s - d.base.tau_bc_s;
    mc.errors.push_back(error);
    mc.mean_nees += error.dot(e.covariance.ldlt().solve(error)) / kRuns;
  }
  return mc;
}

void expectAtTheBound(const DriftCase& d, const MonteCarlo& mc, const Group& g) {
  double sum_sq = 0.0;
  for (const auto& e : mc.errors) sum_sq += e.segment(g.offset, g.size).squaredNorm();
  const double rmse = std::sqrt(sum_sq / kRuns);
  const double crb = std::sqrt(mc.bound.block(g.offset, g.offset, g.size, g.size).trace());
  const double dof = static_cast<double>(g.size * kRuns);
  const double scatter = std::sqrt(chiSquareQuantile(dof, kZ995) / dof);
  EXPECT_LE(rmse / crb, kAim * scatter) << d.name << ", " << g.name << ": RMSE " << rmse << " CRB " << crb;
}

void expectHonestCovariance(const DriftCase& d, const MonteCarlo& mc) {
  const double dof = 7.0 * kRuns;
  EXPECT_GE(mc.mean_nees, chiSquareQuantile(dof, -kZ995) / kRuns) << d.name;
  EXPECT_LE(mc.mean_nees, chiSquareQuantile(dof, kZ995) / kRuns) << d.name;
}

void expectTheFullAim(const DriftCase& d) {
  const MonteCarlo mc = runMonteCarlo(d);
  for (const Group& g : {kRotation, kTranslation, kTimeOffset}) expectAtTheBound(d, mc, g);
  expectHonestCovariance(d, mc);
}

// 1.82 / 1.22 / 1.21, NEES 6.30 (inside its band since D101; 1.84 / 1.22 / 1.28, NEES 5.14 before): the world's rotation drift turns the global positions, kAuto frees
// the odometry translation frame and the rotation rests on rotations alone (forced
// kSameAsAttitude, 20 runs: 1.05 / 1.37 / 1.18, NEES 4.86); the drift's translation in the body
// frame is correlated with its rotation and grows with the distance from the world origin, which
// the isotropic, independent odometry walk cannot represent.
TEST(DriftMonteCarloTest, DISABLED_WorldAlignmentRandomWalkAtTheBound) { expectTheFullAim(driftCases(kDurationS)[0]); }

// 1.40 / 3.13 / 1.59, NEES 7.32 (1.38 / 3.36 / 1.67, NEES 4.29 before D101): no scale state; the odometry's increments are 0.5 % long on
// average and the lever arm absorbs it (|bias| 1.89 mm of the 2.15 mm RMSE, 9.7x the bound on x).
TEST(DriftMonteCarloTest, DISABLED_OdometryScaleDriftAtTheBound) { expectTheFullAim(driftCases(kDurationS)[1]); }

// 1.23 / 1.40 / 1.18, NEES 3.55 (1.31 / 1.57 / 1.35, NEES 2.29 before D101): no walk at all, but
// the variogram of the 10 s initialisation buffer still fits 0.30 mrad/sqrt(s) and 1.35 mm/sqrt(s)
// by its scatter (2.6 mm/sqrt(s) before D101), the window's odometry may wander by that over the
// minute, and its long-horizon information is discarded: the covariance is 1.5-1.9x too large.
// With the walk at zero the window is at the bound (20 runs: 0.71 / 1.06 / 0.97, NEES 6.43).
TEST(DriftMonteCarloTest, DISABLED_WhitePoseNoiseOnBothStreamsAtTheBound) {
  expectTheFullAim(driftCases(kDurationS)[2]);
}

}  // namespace
}  // namespace obscal::test
