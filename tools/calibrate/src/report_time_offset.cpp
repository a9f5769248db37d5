#include "report_time_offset.h"

#include <cstdio>

#include "obscal/core/errors.h"

namespace obscal::tools {

std::optional<TimeOffsetEstimate> searchTimeOffset(const LoadedInput& input, const CalibratorOptions& options,
                                                   std::string& why_not) {
  if (!options.initialise_from_data) {
    why_not = "--no-initialisation: the time offset was not searched (it starts at the prior)";
    return std::nullopt;
  }
  TimeOffsetSearch search;
  search.min_s = options.time_offset_search_min_s;
  search.max_s = options.time_offset_search_max_s;
  try {
    const Trajectory local(input.local);
    if (input.position_sensor) return estimateTimeOffsetFromSpeeds(local, input.global_positions, search);
    return estimateTimeOffsetFromRotationRates(local, Trajectory(input.global_poses), search);
  } catch (const Error& e) {
    why_not = std::string("the time-offset search failed: ") + e.what();
    return std::nullopt;
  }
}

std::optional<report::CorrelationCurve> timeOffsetCurve(const TimeOffsetEstimate& search, bool position_sensor,
                                                        std::string& why_not) {
  // Wire the curve here once TimeOffsetEstimate carries it (calib/initialization/time_offset.h):
  // fill report::CorrelationCurve {tau_s, ncc, chosen_tau_s, chosen_ncc, runner_up_*} and return it.
  char peak[160];
  std::snprintf(peak, sizeof(peak), "tau_bc = %.4g ms, NCC %.3g", 1e3 * search.tau_bc_s, search.correlation);
  why_not = std::string("the time-offset search (") + (position_sensor ? "speed" : "rotation-rate") +
            " cross-correlation, calib/initialization) does not expose its correlation curve yet. Its result on the "
            "whole recording: " + (search.ok ? "accepted, " : "refused, ") + peak + " (" + search.reason + ")";
  return std::nullopt;
}

}  // namespace obscal::tools
