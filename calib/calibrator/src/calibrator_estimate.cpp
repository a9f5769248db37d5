// The calibrator's estimate (calibrator_impl.h): the window's gated result, the model of the whole
// recording where the initialisation decided it, and the split-half check.
#include "calibrator_impl.h"

namespace obscal {

void Calibrator::Impl::applyConsistencyCheck(CalibrationEstimate& out, ConsistencyRefresh refresh) {
  if (!options.consistency_check) {
    out.consistency.note = "not checked: switched off";
    return;
  }
  const bool stale = !last_check || log.global.size() >= last_check_size + last_check_size / 4;
  if (refresh == ConsistencyRefresh::kFresh || stale) {
    checkSplitHalfConsistency(log, decidedOptions(), out);
    last_check = out;
    last_check_size = log.global.size();
    return;
  }
  carryOverConsistency(*last_check, out);
}

CalibrationEstimate Calibrator::Impl::estimate(ConsistencyRefresh refresh) {
  CalibrationEstimate out;
  out.sensor = options.global_kind;
  if (!initialised && !tryInitialise(true)) {
    out.status = initialiser.status();
    out.counts = counts;
    return out;
  }
  // A final estimate uses every sample received; an intermediate one must not consume the newest
  // global samples still waiting for local data beyond them, or asking would change the result.
  processPending(refresh == ConsistencyRefresh::kFresh);
  if (window.size() < 2) {
    out.status = "waiting for data: fewer than 2 keyframes";
    out.counts = counts;
    return out;
  }
  GateResult result;
  try {
    result = gated.solve(noise);
  } catch (const NumericalFailure& e) {
    out.status = e.what();
    out.counts = counts;
    return out;
  }
  out.counts = counts;
  out.time_offset_search = initialiser.timeOffsetSearch();
  out.noise = noise;
  out.noise_estimated = noise_estimated;
  if (gated.lastSolve().failed) {
    out.status = gated.lastSolve().reason;
    return out;
  }
  out.valid = true;
  out.status = initialiser.status();
  if (!own_noise_note.empty()) out.status += "; " + own_noise_note;
  out.T_bc = model->extrinsic();
  out.tau_bc_s = model->timeOffsetValue();
  out.covariance = result.covariance;
  out.parameters = result.parameters;
  out.reprojection = window.reprojection();
  out.odometry_scale = gated.odometryScale();
  out.odometry_translation_frame = window.translationFrame();
  if (!gated.lastSolve().converged) {
    for (ParameterReport& p : out.parameters) {
      p.trusted = false;
      p.solver_issue = gated.lastSolve().reason;
    }
  }
  if (refresh == ConsistencyRefresh::kFresh && adoptModelOfAllData(out)) return out;
  applyConsistencyCheck(out, refresh);
  return out;
}

bool Calibrator::Impl::adoptModelOfAllData(CalibrationEstimate& out) {
  const detail::DataDecisions decisions{
      noise_estimated,
      translation_frame_free && options.odometry_translation_frame == CalibratorOptions::TranslationFrame::kAuto};
  if (!(decisions.noise_from_data || decisions.translation_frame_freed)) return false;
  if (imuBody() || !options.consistency_check || !out.valid) return false;
  if (!detail::adoptModelOfAllData(log, decidedOptions(), decisions, T_ao, keyframe_spacing, out)) return false;
  last_check = out;
  last_check_size = log.global.size();
  return true;
}

CalibratorOptions Calibrator::Impl::decidedOptions() const {
  CalibratorOptions o = options;
  o.odometry_translation_frame = translation_frame_free ? CalibratorOptions::TranslationFrame::kEstimated
                                                        : CalibratorOptions::TranslationFrame::kSameAsAttitude;
  return o;
}

}  // namespace obscal
