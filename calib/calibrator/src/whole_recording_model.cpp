#include "whole_recording_model.h"

#include <algorithm>
#include <cmath>
#include <future>
#include <sstream>
#include <thread>

#include "fixed_noise_options.h"
#include "obscal/calib/calibrator.h"
#include "obscal/calib/consistency_check.h"
#include "translation_frame.h"

namespace obscal::detail {
namespace {

bool materiallyDifferent(double a, double b) { return std::max(a, b) > kMaterialNoiseChange * std::min(a, b); }

// A walk about another point differs materially when the point moves by more than this (m).
constexpr double kMaterialCentreChange = 0.25;

bool materiallyDifferent(const NoiseLevels& a, const NoiseLevels& b, GlobalSensorKind kind) {
  if (a.world_drift_centre_a.has_value() != b.world_drift_centre_a.has_value()) return true;
  if (a.world_drift_centre_a &&
      (a.world_drift_centre_a->position - b.world_drift_centre_a->position).norm() > kMaterialCentreChange) {
    return true;
  }
  const bool translation = materiallyDifferent(a.local_translation_m_per_sqrt_s, b.local_translation_m_per_sqrt_s) ||
                           materiallyDifferent(a.global_translation_m, b.global_translation_m);
  if (kind == GlobalSensorKind::kPosition) return translation;  // its rotation levels are not estimated
  return translation || materiallyDifferent(a.local_rotation_rad_per_sqrt_s, b.local_rotation_rad_per_sqrt_s) ||
         materiallyDifferent(a.global_rotation_rad, b.global_rotation_rad);
}

// The odometry with the estimate's nuisances applied to its translation increments, each turned by
// its translation frame and scaled, s Exp(eps) r_m in the body frame (D33): the level fit would read
// a scale error (it grows with the distance travelled) or a frame error (with the distance too,
// perpendicular to the path) as a translation walk.
std::vector<StampedPose> withOdometryNuisances(const std::vector<StampedPose>& poses,
                                               const std::optional<OdometryScaleEstimate>& scale,
                                               const std::optional<Eigen::Vector3d>& frame_rad) {
  if ((!scale && !frame_rad) || poses.empty()) return poses;
  const SO3 frame = frame_rad ? SO3::Exp(*frame_rad) : SO3();
  std::vector<StampedPose> out = poses;
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const double s = scale ? scale->at((poses[i - 1].t_ns + poses[i].t_ns) / 2) : 1.0;
    const SO3& C = poses[i - 1].T_ab.rotation();
    const Eigen::Vector3d r_m = C.inverse().act(poses[i].T_ab.translation() - poses[i - 1].T_ab.translation());
    out[i].T_ab = SE3(poses[i].T_ab.rotation(), out[i - 1].T_ab.translation() + C.act(s * frame.act(r_m)));
  }
  return out;
}

// Whether the whole recording, against the estimate's extrinsic (which rests on the rotations where
// the frame is free), still shows the translation frame's disagreement that the initialisation took
// for a frame error; `note` says what it found. At initialisation the disagreement was measured on
// the first seconds against the hand-eye rotation, whose own error the test does not count (world
// drift of the global stream puts it at several mrad: in 2 of 40 runs of the simulated world drift
// a disagreement of 3.7-3.8 sd came with a hand-eye error of 6-9 mrad).
bool frameErrorConfirmed(const Trajectory& local, const MeasurementLog& log, const CalibratorOptions& options,
                         const CalibrationEstimate& estimate, std::string& note) {
  const std::optional<TranslationFrameDisagreement> d =
      translationFrameDisagreement(translationIncrements(local, log.global, estimate.T_bc, estimate.tau_bc_s));
  if (!d) {
    note = "the whole recording's translation increments do not span two directions";
    return true;  // nothing against the initialisation's decision
  }
  constexpr double kDegPerRad = 180.0 / M_PI;
  std::ostringstream text;
  text << "the whole recording's translation directions disagree with its rotations by " << d->angle_rad * kDegPerRad
       << " deg (sd " << d->angle_sd_rad * kDegPerRad << " deg)";
  const bool confirmed = d->freesTheFrame(options.tolerances.rotation_rad);
  if (!confirmed) text << ": the odometry's translation frame is its attitude's";
  note = text.str();
  return confirmed;
}

// The estimate of the log under the model of its whole recording, when that differs from
// `estimate`'s: the noise levels (when estimated) differ materially, or a translation frame freed at
// initialisation is not confirmed (`decisions`). Split-half checked under that model; `note` names
// it. The halves need only the model, so they are calibrated while the whole log is (the result
// does not depend on it).
std::optional<CalibrationEstimate> recalibrateWithModelOfAllData(const MeasurementLog& log,
                                                                 const CalibratorOptions& options,
                                                                 const DataDecisions& decisions,
                                                                 const CalibrationEstimate& estimate, const SE3& T_ao,
                                                                 Timestamp keyframe_spacing, const NoiseFitOptions& fit,
                                                                 std::string& note) {
  if (log.body != BodySensorKind::kOdometry || log.local.size() < 2) return std::nullopt;
  std::vector<std::string> notes;
  bool changed = false;
  // The frame first: the levels are measured with it applied only where it stays free.
  CalibratorOptions again_options = options;
  std::optional<Eigen::Vector3d> frame = estimate.odometry_translation_frame;
  if (decisions.translation_frame_freed) {
    std::string frame_note;
    if (!frameErrorConfirmed(Trajectory(log.local), log, options, estimate, frame_note)) {
      again_options.odometry_translation_frame = CalibratorOptions::TranslationFrame::kSameAsAttitude;
      frame.reset();
      changed = true;
      notes.push_back(frame_note);
    }
  }
  NoiseLevels all = estimate.noise;
  if (decisions.noise_from_data) {
    LocalStream local(options.max_local_gap_s);
    for (const StampedPose& p : withOdometryNuisances(log.local, estimate.odometry_scale, frame)) local.push(p);
    const std::vector<NoiseSample> samples =
        keyframeNoiseSamples(local, log.global, estimate.tau_bc_s, keyframe_spacing);
    if (samples.size() >= kMinimumNoiseSamples) {
      const std::unique_ptr<GlobalSensorModel> model = GlobalSensorModel::make(options);
      model->setExtrinsic(estimate.T_bc);
      const NoiseLevels levels = model->estimateNoise(samples, T_ao, estimate.noise, fit);
      if (materiallyDifferent(levels, estimate.noise, log.sensor)) {
        all = levels;
        changed = true;
        notes.push_back("noise levels of all " + std::to_string(samples.size()) + " keyframes: " + noiseLevelsText(all));
      }
    }
  }
  if (!changed) return std::nullopt;

  std::future<CalibrationEstimate> whole = std::async(std::launch::async, [&] {
    Calibrator again(withFixedNoise(again_options, all));
    replay(log, again);
    return again.estimate(ConsistencyRefresh::kFresh);
  });
  const HalvesSchedule schedule =
      std::thread::hardware_concurrency() >= 3 ? HalvesSchedule::kConcurrent : HalvesSchedule::kOneAfterOther;
  const SplitHalves split = calibrateSplitHalves(log, again_options, all, schedule);
  CalibrationEstimate out = whole.get();
  if (!out.valid) return std::nullopt;
  judgeSplitHalves(split, out);
  out.noise_estimated = estimate.noise_estimated;
  note.clear();
  for (const std::string& n : notes) note += (note.empty() ? "" : "; ") + n;
  return out;
}

bool halvesDisagree(const CalibrationEstimate& e) {
  return std::any_of(e.parameters.begin(), e.parameters.end(),
                     [](const ParameterReport& p) { return p.halves_disagreement.has_value(); });
}

}  // namespace

bool adoptModelOfAllData(const MeasurementLog& log, const CalibratorOptions& options, const DataDecisions& decisions,
                         const SE3& T_ao, Timestamp keyframe_spacing, CalibrationEstimate& estimate) {
  std::string model;
  NoiseFitOptions fit;
  std::optional<CalibrationEstimate> again =
      recalibrateWithModelOfAllData(log, options, decisions, estimate, T_ao, keyframe_spacing, fit, model);
  if (!again) return false;
  if (halvesDisagree(*again) && again->noise.world_drift_centre_a) {
    // Three more parameters fit a drifting odometry too; the halves refuse what they do not
    // describe, and the walk about the body is the other candidate (D117; EuRoC V1_02's VIO).
    estimate.status += "; not used, as the halves disagree under them: " + model;
    fit.fixed_point = false;
    again = recalibrateWithModelOfAllData(log, options, decisions, estimate, T_ao, keyframe_spacing, fit, model);
    if (!again) return false;
  }
  if (halvesDisagree(*again)) {
    estimate.status += "; not used, as the halves disagree under them: " + model;
    return false;
  }
  again->status = estimate.status + "; " + model;
  estimate = std::move(*again);
  return true;
}

}  // namespace obscal::detail
