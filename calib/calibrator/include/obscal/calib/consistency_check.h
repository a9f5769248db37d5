// The split-half consistency check: do the data agree with themselves? (docs/derivations.md (D44))
//
// The reported covariance is only as honest as the noise model. When the model misses an error
// (odometry that drifts more than modelled, a global sensor whose world frame wanders), two halves
// of the recording give estimates that differ by far more than their covariances allow, although
// each is "precise". The check calibrates the first and the second half of the global stream's span
// separately, with the full run's noise levels and odometry model, and, per parameter block that
// is trusted in the full estimate and determined in both halves, computes the Mahalanobis distance
// of the difference, d^T (P_first + P_second)^-1 d. Above the 99.9 % chi-square quantile of the
// block's dimension (16.27 for 3, 10.83 for 1: splitHalfQuantile) the block is marked untrusted, with
// the difference and the distance as its cause (ParameterReport::halves_disagreement). A block the
// halves cannot determine is not judged.
// It runs inside the engine (Calibrator::estimate), so every front end reaches the same verdict.
// The two halves are calibrated concurrently, the first on a thread of its own (std::async), or
// one after the other where the caller runs more beside them (HalvesSchedule); the outcome does
// not depend on it.
#pragma once

#include <string>

#include "obscal/calib/calibration_result.h"
#include "obscal/calib/calibrator_options.h"
#include "obscal/calib/measurement_log.h"
#include "obscal/calib/noise_levels.h"
#include "obscal/core/time.h"

namespace obscal {

// Runs the check on `log` and marks the inconsistent blocks of `estimate` untrusted (their
// halves_disagreement set); `estimate.consistency` receives the outcome. `options` are the full
// run's, with the noise levels it used. The same as judgeSplitHalves(calibrateSplitHalves(log,
// options, estimate.noise), estimate) for a valid estimate.
void checkSplitHalfConsistency(const MeasurementLog& log, const CalibratorOptions& options,
                               CalibrationEstimate& estimate);

// The check in its two steps, for a caller that knows the levels before the estimate (the
// whole-recording levels, whole_recording_model.h: the halves are calibrated while the whole log is).
// calibrateSplitHalves calibrates both halves of `log` with `options` and the levels `noise` fixed;
// `note` says why they are missing when `calibrated` is false.
struct SplitHalves {
  bool calibrated = false;
  std::string note;
  CalibrationEstimate halves[2];
  Timestamp begin_ns = 0, middle_ns = 0, end_ns = 0;
};
// kOneAfterOther is for a caller that calibrates something else meanwhile on a machine of two
// cores: three threads on two cores would slow the longest (the whole log, twice a half) by a
// third, where the halves one after the other take as long as it does beside it.
enum class HalvesSchedule { kConcurrent, kOneAfterOther };
SplitHalves calibrateSplitHalves(const MeasurementLog& log, const CalibratorOptions& options, const NoiseLevels& noise,
                                 HalvesSchedule schedule = HalvesSchedule::kConcurrent);
// Compares the halves under `estimate` (calibrated with the same levels) as checkSplitHalfConsistency does.
void judgeSplitHalves(const SplitHalves& split, CalibrationEstimate& estimate);

// Applies an earlier check's outcome to a newer estimate without running it again: the outcome is
// copied, and every block the earlier check found inconsistent is untrusted again (live tools reuse
// a check until the data have grown; Calibrator::estimate with ConsistencyRefresh::kIfStale).
void carryOverConsistency(const CalibrationEstimate& checked, CalibrationEstimate& estimate);

// The squared distance above which a block of `dimension` (1 or 3) is rejected: 99.9 % quantile.
double splitHalfQuantile(int dimension);

}  // namespace obscal
