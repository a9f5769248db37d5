// The model of a final estimate revised on the whole recording (docs/calibrator.md, "Known
// limitations": one noise level per stream; "Odometry translation frame"; issue 10): its noise
// levels and its odometry translation frame, both decided at initialisation on the first seconds.
//
// Why: at initialisation the levels are estimated on the initialisation buffer alone
// (initialisation_duration_s, 10 s by default; noise_levels.h). A random walk of the odometry is
// resolved only over longer spans: on those seconds the fit mistakes scatter for a walk, or misses
// one, so a window over white data can be given a walk it does not have (information over long
// spans discarded, a covariance too large), and a drifting one none. The translation frame (D45)
// is freed at initialisation when the odometry's translation directions disagree with the hand-eye
// rotation; the test does not count that rotation's own error, and a frame freed on it costs the
// extrinsic rotation the translations' information. On the whole recording it is measured against the
// estimate.
//
// Contract
//   keyframeNoiseSamples: one NoiseSample per keyframe spacing, at the body time t_c + tau of each
//   global measurement that the local stream covers outside its gaps (the initialisation's rule).
//   adoptModelOfAllData: at the estimate's extrinsic and time offset, when the initialisation freed
//   the translation frame, its disagreement on the whole log (the initialisation's rule,
//   TranslationFrameDisagreement::freesTheFrame), then the levels of the whole log (when
//   `decisions` says they came from the data), measured on the odometry with the estimate's scale
//   and, where it stays free, its frame applied. When a level differs from the estimate's by more
//   than the factor kMaterialNoiseChange, or the frame's disagreement is not confirmed, the log is
//   calibrated again with the new levels fixed and the frame tied, and split-half checked under
//   that model. That estimate, with its check, replaces `estimate` (true) only when the halves
//   agree on every block: the check is the engine's test of whether a model describes the data.
//   The whole log's levels may turn the walk about a fixed point of the global world (D117); when
//   the halves refuse those, the levels with the walk about the body are the second candidate,
//   checked the same way (EuRoC V1_02's VIO drifts about the body, and its halves say so).
//   The levels fit a walk plus white noise; fr1/xyz's discrepancy is neither, and its halves
//   disagree under its whole recording's levels, both candidates: `estimate` then stands, its
//   status naming the refused models (false). Also false,
//   `estimate` unchanged, when the log gives too few samples, the model holds, or the second
//   calibration fails. Only for an odometry body: an IMU's levels are its data sheet's. `estimate`
//   has not been checked yet; when false the caller checks it.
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

// What the initialisation decided from its buffer that the whole recording may revise.
struct DataDecisions {
  bool noise_from_data = false;          // the levels were estimated (CalibratorOptions::estimate_noise_from_data)
  bool translation_frame_freed = false;  // kAuto freed the odometry's translation frame (D45)
};

// `options`: the run's, with its translation-frame decision; `T_ao`, `keyframe_spacing`: the
// initialisation's.
bool adoptModelOfAllData(const MeasurementLog& log, const CalibratorOptions& options, const DataDecisions& decisions,
                         const SE3& T_ao, Timestamp keyframe_spacing, CalibrationEstimate& estimate);

}  // namespace obscal::detail
