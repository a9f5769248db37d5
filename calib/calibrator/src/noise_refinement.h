// The noise levels of a final estimate, re-estimated on the whole recording (docs/calibrator.md,
// "Known limitations": one noise level per stream; issue 10).
//
// Why: at initialisation the levels are estimated on the initialisation buffer alone
// (initialisation_duration_s, 10 s by default; noise_levels.h), whose variogram reaches horizons of
// a quarter of it. A random walk of the odometry is only resolved at longer horizons: on that
// buffer its slope is the scatter of a few short lags, so a window over white data is given a walk
// it does not have (information over long horizons discarded, a covariance too large). On the whole
// recording the horizons reach max_horizon_s.
//
// Contract
//   keyframeNoiseSamples: one NoiseSample per keyframe spacing, at the body time t_c + tau of each
//   global measurement that the local stream covers outside its gaps (the initialisation's rule).
//   adoptNoiseOfAllData: the levels of the whole log at the estimate's extrinsic and time offset;
//   when one of them differs from the estimate's by more than the factor kMaterialNoiseChange, the
//   log is calibrated again with the new levels fixed and split-half checked under them. That
//   estimate, with its check, replaces `estimate` (true) only when the halves agree on every block:
//   the check is the engine's test of whether a noise model describes the data. The variogram fits
//   a walk plus white noise; V1_02's and fr1/xyz's discrepancies are neither, their whole
//   recordings give smaller levels than their first 10 s, and their halves disagree under them:
//   `estimate` then stands, its status naming the refused levels (false). Also false, `estimate`
//   unchanged, when the log gives too few samples, the levels hold, or the second calibration
//   fails. Only for an odometry body: an IMU's levels are its data sheet's. `estimate` has not been
//   checked yet; when false the caller checks it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "global_sensor_model.h"
#include "local_stream.h"
#include "obscal/calib/calibration_result.h"
#include "obscal/calib/calibrator_options.h"
#include "obscal/calib/measurement_log.h"
#include "obscal/calib/noise_levels.h"

namespace obscal::detail {

constexpr double kMaterialNoiseChange = 1.25;

template <typename Globals>
std::vector<NoiseSample> keyframeNoiseSamples(const LocalStream& local, const Globals& globals, double tau_bc_s,
                                              Timestamp keyframe_spacing) {
  std::vector<NoiseSample> samples;
  for (const GlobalMeasurement& m : globals) {
    const Timestamp t_b = m.t_c_ns + fromSeconds(tau_bc_s);
    if (!local.covers(t_b) || local.inGap(t_b)) continue;
    if (!samples.empty() && m.t_c_ns - samples.back().t_ns < keyframe_spacing) continue;
    samples.push_back({m.t_c_ns, local.poseAt(t_b), m.T_ac, m.r_ca_a});
  }
  return samples;
}

// `options`: the run's, with its translation-frame decision; `T_ao`, `keyframe_spacing`: the
// initialisation's.
bool adoptNoiseOfAllData(const MeasurementLog& log, const CalibratorOptions& options, const SE3& T_ao,
                         Timestamp keyframe_spacing, CalibrationEstimate& estimate);

}  // namespace obscal::detail
