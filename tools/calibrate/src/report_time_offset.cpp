#include "report_time_offset.h"

namespace obscal::tools {

std::optional<report::CorrelationCurve> timeOffsetCurve(const CalibrationEstimate& estimate,
                                                        std::string& why_not) {
  if (!estimate.time_offset_search) {
    why_not = "the time offset was not searched (--no-initialisation, or the calibrator did not initialise): it starts "
              "at the prior";
    return std::nullopt;
  }
  const TimeOffsetEstimate& search = *estimate.time_offset_search;
  if (search.coarse_curve.empty() || !search.peak) {
    why_not = "the time-offset search stopped before correlating: " + search.reason;
    return std::nullopt;
  }
  report::CorrelationCurve curve;
  for (const CorrelationPoint& p : search.coarse_curve) {
    curve.tau_s.push_back(p.tau_bc_s);
    curve.ncc.push_back(p.ncc);
  }
  curve.chosen_tau_s = search.ok ? search.tau_bc_s : search.peak->tau_bc_s;
  curve.chosen_ncc = search.ok ? search.correlation : search.peak->ncc;
  if (search.runner_up) {
    curve.runner_up_tau_s = search.runner_up->tau_bc_s;
    curve.runner_up_ncc = search.runner_up->ncc;
  }
  curve.note = std::string(estimate.sensor == GlobalSensorKind::kPosition ? "speed" : "rotation-rate") + " cross-correlation on the calibrator's "
               "initialisation data: " + (search.ok ? "accepted" : "refused") + " (" + search.reason + ")";
  return curve;
}

}  // namespace obscal::tools
