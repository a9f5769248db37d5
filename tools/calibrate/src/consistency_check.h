// The split-half consistency check of obscal_calibrate: does the data agree with itself?
//
// The reported covariance is only as honest as the noise model. When the model misses an error
// (odometry that drifts more than configured, a global sensor whose world frame wanders), two
// halves of the recording give estimates that differ by far more than their covariances allow,
// although each is "precise". The check calibrates the first and the second half of the global
// stream's span separately (with the same options) and, per parameter block that is trusted in the
// full estimate and observable in both halves, computes the Mahalanobis distance of the difference,
// d^T (P_first + P_second)^-1 d. Above the 99.9 % chi-square quantile of the block's dimension
// (16.27 for 3, 10.83 for 1), the block is marked untrusted and the reason gives both estimates and
// the distance. A block the halves cannot determine is not judged.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "input_streams.h"
#include "obscal/calib/calibration_result.h"
#include "obscal/calib/calibrator_options.h"

namespace obscal::tools {

struct ConsistencyResult {
  bool checked = false;    // false when a half could not be calibrated (too short, not initialised)
  std::string note;        // why it was not checked, or a one-line summary
  int blocks_rejected = 0;
  // For the report: the halves' estimates (when calibrated), the split times, and per judged block
  // the Mahalanobis distance in standard deviations.
  std::vector<CalibrationEstimate> halves;
  Timestamp begin_ns = 0, middle_ns = 0, end_ns = 0;
  std::vector<std::pair<std::string, double>> distances_sigma;
};

// Runs the check and marks inconsistent blocks of `estimate` untrusted (reason and advice set).
ConsistencyResult checkSplitHalfConsistency(const LoadedInput& input, const CalibratorOptions& options,
                                            CalibrationEstimate& estimate);

}  // namespace obscal::tools
