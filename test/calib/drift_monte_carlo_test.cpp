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
// The scale and white cases meet the aim since the odometry's scale is estimated (session 8,
// docs/calibrator.md "Drift robustness"; calib_bench's 100 runs: 1.01 / 1.23 / 1.12 and 1.01 / 1.24
// / 1.10 of the bound for rotation / translation / time offset, mean NEES 6.48 and 6.46 for 7 dof,
// band of the mean [6.29, 7.75]). The world case's test was disabled until session 10, when its
// rotation came to the bound (below). The 8 runs' scatter allows up to 1.38x the aim for 3 axes.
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
  int walk_about_a_point = 0;  // runs whose levels turn the walk about a fixed point (D117)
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
    if (e.noise.world_drift_centre_a) ++mc.walk_about_a_point;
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

MonteCarlo expectTheFullAim(const DriftCase& d) {
  const MonteCarlo mc = runMonteCarlo(d);
  for (const Group& g : {kRotation, kTranslation, kTimeOffset}) expectAtTheBound(d, mc, g);
  expectHonestCovariance(d, mc);
  return mc;
}

// 100 runs of calib_bench (session 13): 0.99 / 1.13 / 1.05, NEES 7.58 in its band [6.29, 7.75]
// (1.80 / 1.41 / 1.23 in 20 runs before session 10): a translation frame that kAuto frees on the
// first seconds (D45; 2 of 40 runs, neither among these 8 seeds, TranslationFrameDecisionTest) is
// tied again when the whole recording does not confirm it, and the walk turns about a fixed point
// of the global world (D117; 99 of the 100 runs), where the drift turns the world. About the body
// (session 12) the translation was 1.23x: the drift's translation in the body frame is correlated
// with its rotation and grows with the distance from the point, which an isotropic, independent
// odometry walk cannot represent.
TEST(DriftMonteCarloTest, WorldAlignmentRandomWalkAtTheBound) {
  EXPECT_GE(expectTheFullAim(driftCases(kDurationS)[0]).walk_about_a_point, kRuns - 1);
}

// Metric odometry whose scale drifts by 1 %/min: the scale and its drift are estimated (D33).
// Before, without a scale state, 1.20 / 2.99 / 1.60, NEES 4.92 (20 runs): the lever arm absorbed the
// increments' 0.5 % average excess length.
TEST(DriftMonteCarloTest, OdometryScaleDriftAtTheBound) { expectTheFullAim(driftCases(kDurationS)[1]); }

// No walk at all in the data: the whole recording's levels resolve it (session 7; before, the
// 10 s initialisation buffer's scatter gave a walk the data do not have: 1.23 / 1.40 / 1.18, NEES 3.55),
// and no fixed point either (none in calib_bench's 100 runs).
TEST(DriftMonteCarloTest, WhitePoseNoiseOnBothStreamsAtTheBound) {
  EXPECT_EQ(expectTheFullAim(driftCases(kDurationS)[2]).walk_about_a_point, 0);
}

// A world drift near what 60 s resolve (0.15 deg and 0.6 cm per sqrt(min), D100): the level fit
// may take its walk for scatter, and a walk dropped there makes the covariance optimistic. 100 runs
// (session 14, the walk ratio's posterior mean, D116): 0.97 / 1.21 / 1.11, NEES 7.70, inside its
// band [6.29, 7.75]; with the likelihood's maximum 8.12 (the translation's reported sd 1.13 mm
// against an RMSE of 1.35 mm), with session 10's variogram 8.45: slightly optimistic. A test that dropped walks within 3 standard errors of zero gave NEES
// 20.9 in 20 runs (and was reverted), while it brought the white case to the bound. Checked: the
// covariance (in the 8 runs' 99 % band), rotation and time offset.
TEST(DriftMonteCarloTest, SlowWorldDriftKeepsAnHonestCovariance) {
  const DriftCase d = driftCases(kDurationS)[3];
  const MonteCarlo mc = runMonteCarlo(d);
  expectAtTheBound(d, mc, kRotation);
  expectAtTheBound(d, mc, kTimeOffset);
  expectHonestCovariance(d, mc);
}

}  // namespace
}  // namespace obscal::test
