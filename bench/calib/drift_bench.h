// Drift robustness (issue 10): Monte Carlo over the noise and drift of the simulated drift cases
// (test/calib/drift_cases.h: world-alignment random walk, odometry scale drift, white pose noise on
// both streams), each against the Cramer-Rao bound of its true noise and drift model
// (test/calib/drift_bound.h), with the NEES of the reported covariance, a relative-motion hand-eye
// fit (relative_motion_fit.h) and OpenCV's five hand-eye methods beside it; then the same two
// estimators on EuRoC V1_02 (VIO against ground truth, identity expected).
#pragma once

#include <string>

namespace obscal::bench {

// Noise and drift seeds first_seed .. first_seed + runs - 1 (a second set of seeds shows a 100-run
// table's own scatter). `only`: "all", or the case whose name starts with it ("world", "scale",
// "white", "slow").
void runDriftBench(int runs, int first_seed, double duration_s, int pairs, const std::string& only = "all");

// EuRoC V1_02 and TUM fr1/xyz from `data_dir` (the shared data directory), obscal against the
// relative-motion fit; says so and goes on when a recording is missing.
void runV102Comparison(const std::string& data_dir);

}  // namespace obscal::bench
