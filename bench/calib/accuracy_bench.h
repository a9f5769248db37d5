// Accuracy against the physical limit: Monte Carlo over the noise of one general-motion trajectory,
// RMSE per parameter against the Cramer-Rao bounds (cramer_rao.h), and the NEES of the reported
// covariance against its two-sided 95 % chi-square bounds.
#pragma once

namespace obscal::bench {

void runAccuracyBench(int runs);

}  // namespace obscal::bench
