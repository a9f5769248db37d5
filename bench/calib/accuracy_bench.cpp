#include "accuracy_bench.h"

#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include "cramer_rao.h"
#include "noise_runs.h"
#include "statistics.h"

namespace obscal::bench {
namespace {

struct Axis {
  const char* name;
  double unit;  // printed value = SI value * unit
};
const std::array<Axis, 7> kAxes = {{{"rot x [mrad]", 1e3}, {"rot y [mrad]", 1e3}, {"rot z [mrad]", 1e3},
                                    {"trans x [mm]", 1e3}, {"trans y [mm]", 1e3}, {"trans z [mm]", 1e3},
                                    {"tau [ms]", 1e3}}};

struct Block {
  const char* name;
  int offset;
  int size;
};
const std::array<Block, 4> kBlocks = {{{"rotation", 0, 3}, {"translation", 3, 3}, {"time offset", 6, 1},
                                       {"all", 0, 7}}};

// Errors and NEES over all runs.
struct MonteCarlo {
  std::string label;
  std::vector<Vector7d> errors;
  std::vector<Vector7d> reported_sigma;
  std::vector<std::array<double, 4>> nees;  // per block of kBlocks
  int invalid = 0;

  void add(const CalibrationEstimate& e, const test::CalibrationCase& c) {
    if (!e.valid || e.covariance.rows() != 7 || !e.covariance.allFinite()) {
      ++invalid;
      return;
    }
    const Vector7d error = calibrationError(e, c);
    errors.push_back(error);
    reported_sigma.push_back(e.covariance.diagonal().cwiseSqrt());
    std::array<double, 4> n{};
    for (std::size_t b = 0; b < kBlocks.size(); ++b) {
      const Block& k = kBlocks[b];
      const Eigen::MatrixXd P = e.covariance.block(k.offset, k.offset, k.size, k.size);
      const Eigen::VectorXd eb = error.segment(k.offset, k.size);
      n[b] = eb.dot(P.ldlt().solve(eb));
    }
    nees.push_back(n);
  }

  Vector7d rmse() const {
    Vector7d sum = Vector7d::Zero();
    for (const Vector7d& e : errors) sum += e.cwiseAbs2();
    return (sum / static_cast<double>(errors.size())).cwiseSqrt();
  }
  Vector7d meanReportedSigma() const {
    Vector7d sum = Vector7d::Zero();
    for (const Vector7d& s : reported_sigma) sum += s;
    return sum / static_cast<double>(reported_sigma.size());
  }
};

const char* verdict(bool met) { return met ? "met" : "MISSED"; }

void printBounds(const CramerRaoBounds& b) {
  std::printf("\nCramer-Rao bounds at the truth (standard deviations; one general-motion trajectory)\n");
  std::printf("%-14s %12s %12s %12s\n", "parameter", "CRB sim", "CRB model", "predicted");
  for (std::size_t k = 0; k < kAxes.size(); ++k) {
    const int i = static_cast<int>(k);
    std::printf("%-14s %12.4f %12.4f %12.4f\n", kAxes[k].name, std::sqrt(b.simulated(i, i)) * kAxes[k].unit,
                std::sqrt(b.model(i, i)) * kAxes[k].unit, std::sqrt(b.predicted(i, i)) * kAxes[k].unit);
  }
  std::printf("  CRB sim: the data's noise exactly; CRB model: the calibrator's noise model; predicted: error of the\n"
              "  calibrator's weighting under the data's noise (linearised, no robust loss).\n");
}

void printErrors(const MonteCarlo& mc, const CramerRaoBounds& b) {
  const Vector7d rmse = mc.rmse();
  const Vector7d sigma = mc.meanReportedSigma();
  std::printf("\nRMSE over %zu runs, %s (%d runs invalid)\n", mc.errors.size(), mc.label.c_str(), mc.invalid);
  std::printf("%-14s %10s %12s %12s %12s %12s\n", "parameter", "RMSE", "reported sd", "RMSE/CRBsim", "RMSE/CRBmod",
              "RMSE/pred");
  bool all_met = true;
  for (std::size_t k = 0; k < kAxes.size(); ++k) {
    const int i = static_cast<int>(k);
    const double ratio = rmse(i) / std::sqrt(b.simulated(i, i));
    all_met = all_met && ratio <= 1.2;
    std::printf("%-14s %10.4f %12.4f %12.3f %12.3f %12.3f\n", kAxes[k].name, rmse(i) * kAxes[k].unit,
                sigma(i) * kAxes[k].unit, ratio, rmse(i) / std::sqrt(b.model(i, i)),
                rmse(i) / std::sqrt(b.predicted(i, i)));
  }
  std::printf("  aim RMSE <= 1.2 x CRB (simulated noise) on every parameter: %s\n", verdict(all_met));
}

void printNees(const MonteCarlo& mc) {
  const double runs = static_cast<double>(mc.nees.size());
  std::printf("\nNEES of the reported covariance, %s\n", mc.label.c_str());
  std::printf("%-12s %4s %10s %20s %8s %18s\n", "block", "dof", "mean NEES", "95% bounds of mean", "inside",
              "runs in 95% band");
  bool all_inside = true;
  for (std::size_t b = 0; b < kBlocks.size(); ++b) {
    const double dof = kBlocks[b].size;
    std::vector<double> values;
    for (const auto& n : mc.nees) values.push_back(n[b]);
    const double m = mean(values);
    const double lo = chiSquareQuantile(dof * runs, -kZ975) / runs;
    const double hi = chiSquareQuantile(dof * runs, kZ975) / runs;
    // Per run: the two-sided 95 % band of chi-square(dof); about 95 % of runs should fall inside.
    const double run_lo = chiSquareQuantile(dof, -kZ975), run_hi = chiSquareQuantile(dof, kZ975);
    int in_band = 0;
    for (double v : values) in_band += (v >= run_lo && v <= run_hi) ? 1 : 0;
    const bool inside = m >= lo && m <= hi;
    all_inside = all_inside && inside;
    std::printf("%-12s %4.0f %10.3f %9.3f .. %7.3f %8s %17.1f%%\n", kBlocks[b].name, dof, m, lo, hi,
                inside ? "yes" : "NO", 100.0 * in_band / runs);
  }
  std::printf("  aim mean NEES inside its 95%% bounds: %s\n", verdict(all_inside));
}

}  // namespace

void runAccuracyBench(int runs) {
  const test::CalibrationCase c;  // the tests' general motion: 40 s, tau 30 ms, 100 Hz / 20 Hz
  const CalibratorOptions options = test::optionsFor(c);
  std::printf("\n=== Accuracy: %d Monte Carlo runs (noise seeds) on one general motion (seed %u, %.0f s, tau %.0f ms)\n",
              runs, c.seed, c.duration_s, 1e3 * c.tau_bc_s);
  // The simulator's odometry noise first; then odometry drawn from the calibrator's own random-walk
  // model, which separates a mismatch of the noise model from a shortfall of the estimator.
  for (OdometryNoise odometry : {OdometryNoise::kWhitePose, OdometryNoise::kRandomWalk}) {
    std::printf("\n--- odometry noise: %s\n", odometryNoiseName(odometry));
    const simulation::SimulatedData first = simulateNoiseRun(c, 1, odometry);
    const CramerRaoBounds bounds = cramerRaoBounds(c, first.motion, first.global_poses, options, odometry);
    printBounds(bounds);
    MonteCarlo mc{odometryNoiseName(odometry), {}, {}, {}, 0};
    for (int r = 0; r < runs; ++r) {
      mc.add(runCalibrator(c, options, simulateNoiseRun(c, static_cast<std::uint32_t>(1 + r), odometry)), c);
    }
    printErrors(mc, bounds);
    printNees(mc);
  }
}

}  // namespace obscal::bench
